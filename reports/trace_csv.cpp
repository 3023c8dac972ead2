#include "reports/trace_csv.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"

namespace gaitsweep::reports {

const std::vector<double>& Trace::column(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end())
    throw engine::ConfigError(source + ": the trace has no column '" + name +
                              "' (write it with gaitsweep run --trace)");
  return it->second;
}

Trace read_trace(const std::filesystem::path& csv) {
  engine::require_input_file(csv, "trace");
  std::ifstream in(csv);
  if (!in) throw engine::ConfigError("trace: cannot open '" + csv.string() + "'");
  return read_trace(in, csv.string());
}

Trace read_trace(std::istream& in, const std::string& source) {
  Trace t;
  t.source = source;
  std::string line;
  if (!std::getline(in, line)) throw engine::ConfigError(t.source + ": empty trace");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) {
      if (std::find(t.names.begin(), t.names.end(), name) != t.names.end())
        throw engine::ConfigError(t.source + ": the header names column '" + name + "' twice");
      t.names.push_back(name);
    }
  }
  std::vector<std::vector<double>*> cols;
  for (const std::string& n : t.names) cols.push_back(&t.columns[n]);
  std::size_t row = 1;
  while (std::getline(in, line)) {
    ++row;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    for (std::size_t c = 0; c < cols.size(); ++c) {
      double v = 0;
      const auto res = std::from_chars(p, end, v);
      if (res.ec != std::errc())
        throw engine::ConfigError(t.source + ": row " + std::to_string(row) + ", column '" + t.names[c] +
                                  "' is not a number");
      cols[c]->push_back(v);
      p = res.ptr;
      if (c + 1 < cols.size()) {
        if (p >= end || *p != ',')
          throw engine::ConfigError(t.source + ": row " + std::to_string(row) + " has " +
                                    std::to_string(c + 1) + " fields; the header has " +
                                    std::to_string(cols.size()));
        ++p;
      }
    }
  }
  if (row == 1) throw engine::ConfigError(t.source + ": the trace has a header but no rows");
  return t;
}

}  // namespace gaitsweep::reports
