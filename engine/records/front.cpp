#include "engine/records/front.hpp"

#include "engine/enum_names.hpp"

namespace gaitsweep::engine {
namespace {

nlohmann::json optional_json(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json();
}

nlohmann::json to_json(const FrontEstimate& e) {
  nlohmann::json mean = nlohmann::json::array(), se = nlohmann::json::array(), c = nlohmann::json::array();
  for (const auto& v : e.mean) mean.push_back(optional_json(v));
  for (const auto& v : e.std_error) se.push_back(optional_json(v));
  for (const auto& v : e.constraint_value) c.push_back(optional_json(v));
  return {{"runs", e.runs},  {"falls", e.falls}, {"measured", e.measured},  {"mean", mean},
          {"std_error", se}, {"constraints", c}, {"violation", e.violation}};
}

}  // namespace

nlohmann::json to_json(const Front& f) {
  nlohmann::json objectives = nlohmann::json::array();
  for (const FrontObjective& o : f.objectives)
    objectives.push_back({{"metric", o.metric},
                          {"goal", o.maximise ? "max" : "min"},
                          {"reference", optional_json(o.reference)}});
  nlohmann::json gaits = nlohmann::json::array();
  for (const GaitFront& g : f.gaits) {
    nlohmann::json points = nlohmann::json::array();
    for (const FrontPoint& p : g.points) {
      nlohmann::json coords = nlohmann::json::object();
      for (const auto& [name, v] : p.point) coords[name] = v;
      nlohmann::json j{{"candidate", p.candidate},
                       {"point", coords},
                       {"screen", to_json(p.screen)},
                       {"fresh", to_json(p.fresh)},
                       {"status", std::string(name_of(p.status))}};
      if (p.dominated_by) j["dominated_by"] = *p.dominated_by;
      points.push_back(std::move(j));
    }
    gaits.push_back({{"gait", g.gait},
                     {"screened", g.screened},
                     {"feasible", g.feasible},
                     {"hypervolume", optional_json(g.hypervolume)},
                     {"points", points},
                     {"cloud", g.cloud}});
  }
  return {{"objectives", objectives}, {"constraints", f.constraints}, {"validated", f.validated},
          {"holdout", f.holdout},     {"confidence", f.confidence},   {"gaits", gaits}};
}

}  // namespace gaitsweep::engine
