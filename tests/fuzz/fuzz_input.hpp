#pragma once
// What every fuzz target shares: bad input must end as an std::invalid_argument (the CLI's exit 2) or be
// accepted; any other exception, a crash, a sanitizer report or a hang is a defect the fuzzer reports.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace gaitsweep::fuzz {

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

[[noreturn]] inline void fail(const std::string& why) {
  std::fprintf(stderr, "fuzz: %s\n", why.c_str());
  std::abort();
}

/// Runs f; an invalid_argument is the expected answer to bad input, anything else aborts with its message.
template <class F>
void expect_clean_refusal(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument&) {
  } catch (const std::exception& e) {
    fail(std::string("unexpected exception (the CLI would exit 1, not 2): ") + e.what());
  }
}

/// Runs f, which must not throw at all (it works on input the parsers accepted).
template <class F>
void expect_no_exception(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    fail(std::string("accepted input failed later: ") + e.what());
  }
}

/// The input as a file (the readers under test take paths), one per process, rewritten on every input.
inline std::filesystem::path input_file(std::string_view bytes, const char* name) {
  const std::filesystem::path dir = std::filesystem::exists("/dev/shm") ? "/dev/shm" : "/tmp";
  const std::filesystem::path p = dir / ("gaitsweep_fuzz_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary | std::ios::trunc)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  return p;
}

}  // namespace gaitsweep::fuzz
