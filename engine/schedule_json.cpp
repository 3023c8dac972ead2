#include "engine/schedule_json.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/params_json.hpp"
#include "engine/presets.hpp"

namespace gaitsweep::engine {

std::vector<std::pair<std::string_view, std::string_view>> embedded_schedule_files();

namespace {

using nlohmann::json;

void require_keys(const json& o, std::initializer_list<std::string_view> accepted, const std::string& where) {
  if (!o.is_object()) throw ConfigError(where + " must be a JSON object; got " + o.dump());
  for (const auto& [key, v] : o.items()) {
    if (std::find(accepted.begin(), accepted.end(), key) != accepted.end()) continue;
    std::string list;
    for (std::string_view a : accepted) list += (list.empty() ? "" : ", ") + std::string(a);
    throw ConfigError(where + "." + key + " is unknown; accepted: " + list);
  }
}

double number_at(const json& o, const char* key, const std::string& where) {
  if (!o.contains(key)) throw ConfigError(where + "." + key + " is missing");
  const double v = json_number(o[key], where + "." + key);
  if (!std::isfinite(v)) throw ConfigError(where + "." + key + " = " + o[key].dump() + " is not finite");
  return v;
}

// A segment's parameters: its preset's (or `previous`), then its "params".
gaits::ScheduleSegment read_segment(const json& o, const gaits::ScheduleSegment* previous,
                                    const gaits::GaitParams& base, const std::string& where) {
  gaits::ScheduleSegment seg;
  seg.params = previous ? previous->params : base;
  seg.label = previous ? previous->label : "";
  if (o.contains("preset")) {
    if (!o["preset"].is_string())
      throw ConfigError(where + ".preset = " + o["preset"].dump() + " is not a name");
    seg.label = o["preset"].get<std::string>();
    seg.params = preset_params(seg.label);
  }
  if (o.contains("params")) {
    if (!o["params"].is_object()) throw ConfigError(where + ".params must be an object of gait parameters");
    apply_params_json(seg.params, o["params"], where + ".params");
  }
  if (o.contains("label")) {
    if (!o["label"].is_string())
      throw ConfigError(where + ".label = " + o["label"].dump() + " is not a text");
    seg.label = o["label"].get<std::string>();
  }
  if (seg.label.empty()) seg.label = std::string(name_of(seg.params.gait));
  if (o.contains("v_command")) seg.v_command = number_at(o, "v_command", where);
  return seg;
}

struct SpeedPoint {
  double t, v;
};

// The band of gait `k` is [up_to[k-1], up_to[k]); the last has no upper end.
int band_of(const std::vector<double>& up_to, double v) {
  int k = 0;
  while (k < static_cast<int>(up_to.size()) && v >= up_to[static_cast<std::size_t>(k)]) ++k;
  return k;
}

gaits::GaitSchedule speed_schedule(const json& j, const gaits::GaitParams& base, const std::string& where) {
  gaits::GaitSchedule s;
  const json& speed = j["speed"];
  if (!speed.is_array() || speed.empty())
    throw ConfigError(where + ".speed must be a non-empty array of {\"t\": s, \"v\": m/s}");
  std::vector<SpeedPoint> points;
  for (std::size_t i = 0; i < speed.size(); ++i) {
    const std::string at = where + ".speed[" + std::to_string(i) + "]";
    require_keys(speed[i], {"t", "v"}, at);
    points.push_back({number_at(speed[i], "t", at), number_at(speed[i], "v", at)});
    if (i == 0 && points[0].t != 0) throw ConfigError(at + ".t must be 0: the command starts with the run");
    if (i > 0 && !(points[i].t > points[i - 1].t))
      throw ConfigError(at + ".t = " + speed[i]["t"].dump() + " must be after the point before");
  }
  if (!j.contains("gaits") || !j["gaits"].is_array() || j["gaits"].empty())
    throw ConfigError(where + ".gaits must be a non-empty array of {\"preset\", \"params\", \"up_to\"}");
  const json& gaits_j = j["gaits"];
  std::vector<gaits::ScheduleSegment> bands;
  std::vector<double> up_to;
  for (std::size_t k = 0; k < gaits_j.size(); ++k) {
    const std::string at = where + ".gaits[" + std::to_string(k) + "]";
    require_keys(gaits_j[k], {"preset", "params", "label", "up_to"}, at);
    const bool last = k + 1 == gaits_j.size();
    if (last == gaits_j[k].contains("up_to"))
      throw ConfigError(at + (last ? " is the last band and has no up_to (it runs every faster command)"
                                   : ".up_to is missing: every band but the last ends at a speed [m/s]"));
    if (!last) {
      up_to.push_back(number_at(gaits_j[k], "up_to", at));
      if (k > 0 && !(up_to[k] > up_to[k - 1]))
        throw ConfigError(at + ".up_to = " + gaits_j[k]["up_to"].dump() + " must exceed the band before's");
    }
    json o = gaits_j[k];
    o.erase("up_to");
    bands.push_back(read_segment(o, bands.empty() ? nullptr : &bands.back(), base, at));
  }
  // A segment wherever the commanded speed enters another band: each linear piece crosses the band edges
  // between its ends in order.
  auto add = [&](double t, double v, int k) {
    gaits::ScheduleSegment seg = bands[static_cast<std::size_t>(k)];
    seg.t_start = t;
    seg.v_command = v;
    s.segments.push_back(std::move(seg));
  };
  int band = band_of(up_to, points[0].v);
  add(0.0, points[0].v, band);
  for (std::size_t i = 1; i < points.size(); ++i) {
    const SpeedPoint a = points[i - 1], b = points[i];
    const int target = band_of(up_to, b.v);
    while (band != target) {
      const int next = band + (target > band ? 1 : -1);
      const double edge = up_to[static_cast<std::size_t>(std::min(band, next))];
      add(a.t + (edge - a.v) / (b.v - a.v) * (b.t - a.t), edge, next);
      band = next;
    }
  }
  return s;
}

}  // namespace

gaits::GaitSchedule schedule_from_json(const json& j, const gaits::GaitParams& base,
                                       std::string_view where_) {
  const std::string where(where_);
  require_keys(j, {"blend", "segments", "speed", "gaits"}, where);
  if (j.contains("segments") == j.contains("speed"))
    throw ConfigError(where + " needs \"segments\" or \"speed\" (with \"gaits\"), not " +
                      (j.contains("segments") ? "both" : "neither"));
  gaits::GaitSchedule s;
  if (j.contains("speed")) {
    s = speed_schedule(j, base, where);
  } else {
    if (j.contains("gaits")) throw ConfigError(where + ".gaits goes with \"speed\", not with \"segments\"");
    const json& segs = j["segments"];
    if (!segs.is_array() || segs.empty())
      throw ConfigError(where + ".segments must be a non-empty array of {\"t\", \"preset\", \"params\"}");
    for (std::size_t k = 0; k < segs.size(); ++k) {
      const std::string at = where + ".segments[" + std::to_string(k) + "]";
      require_keys(segs[k], {"t", "preset", "params", "label", "v_command"}, at);
      gaits::ScheduleSegment seg = read_segment(segs[k], k ? &s.segments.back() : nullptr, base, at);
      seg.t_start = number_at(segs[k], "t", at);
      s.segments.push_back(std::move(seg));
    }
  }
  if (j.contains("blend")) s.blend = number_at(j, "blend", where);
  return s;
}

json schedule_to_json(const gaits::GaitSchedule& s) {
  json segs = json::array();
  for (const gaits::ScheduleSegment& seg : s.segments) {
    json params = params_to_json(seg.params);
    for (const gaits::ParamInfo& info : gaits::param_table())  // every field, so any base reads it back
      if (!info.key.starts_with("G_") && !params.contains(std::string(info.key)))
        params[std::string(info.key)] = gaits::get_param(seg.params, info.key);
    json o = {{"t", seg.t_start}, {"label", seg.label}, {"params", params}};
    if (seg.v_command) o["v_command"] = *seg.v_command;
    segs.push_back(o);
  }
  return {{"blend", s.blend}, {"segments", segs}};
}

std::vector<std::string> schedule_names() {
  std::vector<std::string> names;
  for (const auto& [stem, text] : embedded_schedule_files()) names.emplace_back(stem);
  std::sort(names.begin(), names.end());
  return names;
}

json schedule_argument(const std::string& arg) {
  for (const auto& [stem, text] : embedded_schedule_files())
    if (stem == arg) return json::parse(text);
  if (!std::filesystem::exists(arg)) {
    std::string names;
    for (const std::string& n : schedule_names()) names += (names.empty() ? "" : ", ") + n;
    throw ConfigError("--schedule " + arg + " is neither a file nor a shipped schedule; shipped: " + names);
  }
  return parse_json_input(read_file(arg, "--schedule"), arg);
}

}  // namespace gaitsweep::engine
