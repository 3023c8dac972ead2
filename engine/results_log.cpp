#include "engine/results_log.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <system_error>

#include <unistd.h>

namespace gaitsweep::engine {
namespace {

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::vector<nlohmann::json> read_results_log(const std::filesystem::path& path, int* torn) {
  std::vector<nlohmann::json> out;
  int bad = 0;
  if (std::filesystem::exists(path)) {
    const std::string text = read_all(path);
    std::size_t start = 0;
    while (start < text.size()) {
      const std::size_t end = text.find('\n', start);
      if (end == std::string::npos) {  // no newline: the write was cut short
        ++bad;
        break;
      }
      const std::string line = text.substr(start, end - start);
      start = end + 1;
      if (line.empty()) continue;
      nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (j.is_discarded() || !j.is_object()) {
        ++bad;
        continue;
      }
      out.push_back(std::move(j));
    }
  }
  if (torn) *torn = bad;
  return out;
}

ResultsLog::ResultsLog(const std::filesystem::path& path) : path_(path) {
  if (std::filesystem::exists(path)) {
    const std::string text = read_all(path);
    const std::size_t keep = text.rfind('\n') == std::string::npos ? 0 : text.rfind('\n') + 1;
    if (keep != text.size()) std::filesystem::resize_file(path, keep);
  }
  file_ = std::fopen(path.c_str(), "ab");
  if (!file_) throw std::runtime_error("cannot open results log '" + path.string() + "' for appending");
}

ResultsLog::~ResultsLog() {
  if (file_) std::fclose(file_);
}

void ResultsLog::append(const std::vector<std::string>& lines) {
  if (lines.empty()) return;
  std::string block;
  for (const std::string& l : lines) {
    block += l;
    block += '\n';
  }
  if (std::fwrite(block.data(), 1, block.size(), file_) != block.size() || std::fflush(file_) != 0)
    throw std::runtime_error("cannot write results log '" + path_.string() + "'");
  ::fsync(::fileno(file_));
}

}  // namespace gaitsweep::engine
