#include "reports/flatten.hpp"

namespace gaitsweep::reports {

Columns flatten(const nlohmann::json& v, const std::string& prefix) {
  Columns out;
  const auto join = [&](const std::string& k) { return prefix.empty() ? k : prefix + "." + k; };
  if (v.is_object()) {
    for (const auto& [k, x] : v.items()) {
      Columns sub = flatten(x, join(k));
      out.insert(out.end(), sub.begin(), sub.end());
    }
  } else if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      // Per-leg objects are named by their leg, not their position.
      const std::string key =
          v[i].is_object() && v[i].contains("leg") ? v[i]["leg"].get<std::string>() : std::to_string(i);
      nlohmann::json x = v[i];
      if (x.is_object()) x.erase("leg");
      Columns sub = flatten(x, join(key));
      out.insert(out.end(), sub.begin(), sub.end());
    }
  } else {
    out.emplace_back(prefix, v);
  }
  return out;
}

std::string csv_field(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

}  // namespace gaitsweep::reports
