#include "search/shard.hpp"

#include <charconv>
#include <cstdlib>
#include <string>

#include "engine/config_error.hpp"

namespace gaitsweep::search {
namespace {

bool parse_u64(const std::string& s, std::uint64_t& out) {
  const auto res = std::from_chars(s.data(), s.data() + s.size(), out);
  return res.ec == std::errc() && res.ptr == s.data() + s.size() && !s.empty();
}

}  // namespace

Shard parse_shard(const std::string& text) {
  Shard s;
  std::string what = "--shard " + text;  // how the shard is named in errors
  if (text == "auto") {
    const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
    const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
    const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
    auto shown = [](const char* v) {
      if (!v) return std::string("unset");
      std::string q(1, '"');
      q.append(v).push_back('"');
      return q;
    };
    what = "--shard auto (SLURM_ARRAY_TASK_ID " + shown(id) + ", SLURM_ARRAY_TASK_COUNT " + shown(count) +
           (min ? ", SLURM_ARRAY_TASK_MIN " + shown(min) : std::string()) + ")";
    std::uint64_t base = 0;
    if (!id || !count || !parse_u64(id, s.index) || !parse_u64(count, s.count) ||
        (min && !parse_u64(min, base)))
      throw engine::ConfigError(
          what +
          ": needs SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT as whole numbers in the "
          "environment (a Slurm job array)");
    if (s.index < base)
      throw engine::ConfigError(what +
                                " is out of range; expected SLURM_ARRAY_TASK_MIN <= SLURM_ARRAY_TASK_ID");
    s.index -= base;
  } else {
    const std::size_t slash = text.find('/');
    if (slash == std::string::npos || !parse_u64(text.substr(0, slash), s.index) ||
        !parse_u64(text.substr(slash + 1), s.count))
      throw engine::ConfigError(what + " is invalid; expected i/N (e.g. 0/4) or auto");
  }
  if (s.count == 0 || s.index >= s.count)
    throw engine::ConfigError(what + " is out of range: shard " + std::to_string(s.index) + " of " +
                              std::to_string(s.count) + "; expected 0 <= i < N");
  return s;
}

}  // namespace gaitsweep::search
