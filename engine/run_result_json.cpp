#include "engine/run_result_json.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/run_result_fields.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::engine {
namespace {

using nlohmann::json;

json finite(double v) {
  return std::isfinite(v) ? json(v) : json(nullptr);
}

struct Writer {
  json& j;
  void operator()(const std::string& k, const double& v) const { j[k] = finite(v); }
  void operator()(const std::string& k, const std::optional<double>& v) const {
    j[k] = v ? finite(*v) : json(nullptr);
  }
  void operator()(const std::string& k, const bool& v) const { j[k] = v; }
  void operator()(const std::string& k, const long& v) const { j[k] = v; }
  template <int N>
  void operator()(const std::string& k, const Eigen::Matrix<double, N, 1>& v) const {
    json a = json::array();
    for (int i = 0; i < N; ++i) a.push_back(finite(v[i]));
    j[k] = a;
  }
};

struct Reader {
  const json& j;
  std::string_view where;
  [[noreturn]] void bad(const std::string& k, const char* expected) const {
    throw ConfigError(std::string(where) + ": " + k + " = " + j[k].dump() + " is not " + expected);
  }
  const json* at(const std::string& k) const {
    const auto it = j.find(k);
    return it == j.end() ? nullptr : &*it;
  }
  static double number(const json& v) {
    return v.is_null() ? std::numeric_limits<double>::quiet_NaN() : v.get<double>();
  }
  void operator()(const std::string& k, double& v) const {
    if (const json* x = at(k)) {
      if (!x->is_number() && !x->is_null()) bad(k, "a number or null");
      v = number(*x);
    }
  }
  void operator()(const std::string& k, std::optional<double>& v) const {
    if (const json* x = at(k)) {
      if (!x->is_number() && !x->is_null()) bad(k, "a number or null");
      v = x->is_null() ? std::nullopt : std::optional<double>(x->get<double>());
    }
  }
  void operator()(const std::string& k, bool& v) const {
    if (const json* x = at(k)) {
      if (!x->is_boolean()) bad(k, "true or false");
      v = x->get<bool>();
    }
  }
  void operator()(const std::string& k, long& v) const {
    if (const json* x = at(k)) {
      if (!x->is_number_integer()) bad(k, "a whole number");
      v = x->get<long>();
    }
  }
  template <int N>
  void operator()(const std::string& k, Eigen::Matrix<double, N, 1>& v) const {
    if (const json* x = at(k)) {
      if (!x->is_array() || x->size() != N) bad(k, "an array of the right length");
      for (int i = 0; i < N; ++i) {
        if (!(*x)[i].is_number() && !(*x)[i].is_null()) bad(k, "an array of numbers");
        v[i] = number((*x)[i]);
      }
    }
  }
};

}  // namespace

json to_json(const RunResult& r) {
  json j;
  j["status"] = std::string(name_of(r.status));
  if (r.status == RunStatus::failed) j["failure"] = r.failure;
  for_each_metric(r, Writer{j});
  json legs = json::array();
  for (int i = 0; i < 4; ++i)
    legs.push_back({{"leg", gaits::kLegNames[i]},
                    {"stance_time", r.legs[i].stance ? finite(*r.legs[i].stance) : json(nullptr)},
                    {"swing_time", r.legs[i].swing ? finite(*r.legs[i].swing) : json(nullptr)},
                    {"stance_count", r.legs[i].stance_count},
                    {"swing_count", r.legs[i].swing_count}});
  j["legs"] = legs;
  if (!r.segments.empty()) {
    json segments = json::array();
    for (const SegmentResult& seg : r.segments) {
      json o = {{"label", seg.label}, {"nearest_gait", seg.nearest_gait}};
      for_each_segment_metric(seg, Writer{o});
      segments.push_back(o);
    }
    j["segments"] = segments;
  }
  return j;
}

RunResult run_result_from_json(const json& j, std::string_view where) {
  if (!j.is_object()) throw ConfigError(std::string(where) + ": a run result must be a JSON object");
  RunResult r;
  const std::optional<RunStatus> status = j.contains("status") && j["status"].is_string()
                                              ? find_enum<RunStatus>(j["status"].get<std::string>())
                                              : std::nullopt;
  if (!status)
    throw ConfigError(std::string(where) +
                      ": status = " + (j.contains("status") ? j["status"].dump() : "missing") +
                      " is invalid; accepted: " + accepted_names<RunStatus>());
  r.status = *status;
  if (r.status == RunStatus::failed) r.failure = j.value("failure", std::string());
  for_each_metric(r, Reader{j, where});
  if (j.contains("legs")) {
    const json& legs = j["legs"];
    if (!legs.is_array() || legs.size() != 4)
      throw ConfigError(std::string(where) + ": legs must be an array of four objects");
    for (int i = 0; i < 4; ++i) {
      const json& l = legs[i];
      if (!l.is_object())
        throw ConfigError(std::string(where) + ": legs[" + std::to_string(i) + "] is not an object");
      const Reader read{l, where};
      read("stance_time", r.legs[i].stance);
      read("swing_time", r.legs[i].swing);
      long n = 0;
      read("stance_count", n);
      r.legs[i].stance_count = static_cast<int>(n);
      n = 0;
      read("swing_count", n);
      r.legs[i].swing_count = static_cast<int>(n);
    }
  }
  if (j.contains("segments")) {
    const json& segments = j["segments"];
    if (!segments.is_array()) throw ConfigError(std::string(where) + ": segments must be an array");
    for (std::size_t k = 0; k < segments.size(); ++k) {
      const json& o = segments[k];
      const std::string at = std::string(where) + ": segments[" + std::to_string(k) + "]";
      if (!o.is_object()) throw ConfigError(at + " is not an object");
      SegmentResult seg;
      seg.label = o.value("label", std::string());
      seg.nearest_gait = o.value("nearest_gait", std::string());
      for_each_segment_metric(seg, Reader{o, at});
      r.segments.push_back(std::move(seg));
    }
  }
  return r;
}

}  // namespace gaitsweep::engine
