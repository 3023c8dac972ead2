#include "reports/sorted_results.hpp"

#include <algorithm>
#include <fstream>
#include <string>
#include <vector>

namespace gaitsweep::reports {

std::size_t for_each_result_sorted(const std::filesystem::path& log,
                                   const std::function<void(const nlohmann::json&)>& visit) {
  struct Entry {
    std::uint64_t index;
    std::streamoff offset;
  };
  std::vector<Entry> entries;
  std::ifstream in(log, std::ios::binary);
  if (!in) return 0;
  std::string line;
  std::streamoff at = 0;
  while (std::getline(in, line)) {
    const std::streamoff next = in.tellg();
    const bool complete = !in.eof();  // the last line without its newline is a torn write
    if (complete && !line.empty()) {
      const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
      if (!j.is_discarded() && j.is_object() && j.contains("index"))
        entries.push_back({j["index"].get<std::uint64_t>(), at});
    }
    at = next;
  }
  std::stable_sort(entries.begin(), entries.end(),
                   [](const Entry& a, const Entry& b) { return a.index < b.index; });
  in.clear();
  for (const Entry& e : entries) {
    in.seekg(e.offset);
    std::getline(in, line);
    visit(nlohmann::json::parse(line));
  }
  return entries.size();
}

}  // namespace gaitsweep::reports
