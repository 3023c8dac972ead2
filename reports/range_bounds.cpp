#include "reports/range_bounds.hpp"

#include <cmath>

namespace gaitsweep::reports {

std::vector<BoundFinding> bound_findings(const std::vector<engine::DimensionRange>& ranges,
                                         const std::vector<nlohmann::json>& best) {
  std::vector<BoundFinding> out;
  if (best.empty()) return out;
  for (const engine::DimensionRange& r : ranges) {
    if (!(r.high > r.low)) continue;  // a single value has no face to lie on
    // A grid's extreme value, or within 5 % of a continuous range's width: a sampled range rarely puts its
    // best exactly on a face (of 1 000 uniform points, 2 or 3 lie within 5 % of two given faces).
    const double near = (r.continuous ? kNearBound : 1e-6) * (r.high - r.low);
    for (const bool upper : {false, true}) {
      BoundFinding f{.continuous = r.continuous,
                     .dimension = r.name,
                     .upper = upper,
                     .bound = upper ? r.high : r.low,
                     .answer = false,
                     .count = 0,
                     .of = best.size()};
      for (std::size_t i = 0; i < best.size(); ++i) {
        const nlohmann::json& p = best[i];
        if (!p.is_object() || !p.contains(r.name) || !p[r.name].is_number()) continue;
        const bool on = std::abs(p[r.name].get<double>() - f.bound) <= near;
        f.count += on ? 1 : 0;
        if (i == 0) f.answer = on;
      }
      if (f.answer || 2 * f.count >= f.of + (f.of > 1 ? 1 : 0)) out.push_back(f);
    }
  }
  return out;
}

nlohmann::json to_json(const BoundFinding& f) {
  return {{"dimension", f.dimension}, {"side", f.upper ? "upper" : "lower"},
          {"bound", f.bound},         {"answer", f.answer},
          {"count", f.count},         {"of", f.of},
          {"text", bound_text(f)}};
}

std::string bound_text(const BoundFinding& f) {
  std::string who;
  if (f.of == 1) {
    who = "the answer";
  } else if (f.answer) {
    who = "the answer and " + std::to_string(f.count) + " of the " + std::to_string(f.of) + " best";
  } else {
    who = std::to_string(f.count) + " of the " + std::to_string(f.of) + " best (not the answer)";
  }
  return f.dimension + " at its " + (f.upper ? "upper" : "lower") + " bound " +
         nlohmann::json(f.bound).dump() + (f.continuous ? " (within 5 % of the range)" : "") + " for " + who +
         ": the optimum may lie outside the range";
}

}  // namespace gaitsweep::reports
