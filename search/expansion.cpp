#include "search/expansion.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "gaits/gait_params.hpp"

namespace gaitsweep::search {
namespace {

std::string number(double v) {
  return nlohmann::json(v).dump();
}

// A grown grid value without the arithmetic's last bits (0.03 + 0.01 is 0.049999999999999996).
double tidy(double x) {
  return std::round(x * 1e12) / 1e12;
}

}  // namespace

Expansion expanded_spec(const SearchSpec& spec, const std::vector<BindingBound>& bounds) {
  Expansion out;
  nlohmann::json j = to_json(spec);
  j.erase("expand");
  bool moved = false;
  for (std::size_t i = 0; i < spec.dimensions.size(); ++i) {
    const Dimension& d = spec.dimensions[i];
    for (const bool upper : {false, true}) {
      if (std::none_of(bounds.begin(), bounds.end(),
                       [&](const BindingBound& b) { return b.dimension == d.name && b.upper == upper; }))
        continue;
      const char* side = upper ? "upper" : "lower";
      if (d.scenario_field) {
        out.moves.push_back(d.name + ": a scenario field; its " + side + " bound is not grown");
        continue;
      }
      const gaits::ParamInfo* f = gaits::find_field(gaits::param_table(), d.name);
      if (!f) continue;
      nlohmann::json& dim = j["dimensions"][i];
      if (d.discrete()) {
        std::vector<double> v = d.values;
        std::sort(v.begin(), v.end());
        if (v.size() < 2) continue;
        const double step = upper ? v[v.size() - 1] - v[v.size() - 2] : v[1] - v[0];
        std::vector<double> added;
        for (int k = 1; k <= 2; ++k) {
          const double x = tidy(upper ? v.back() + k * step : v.front() - k * step);
          if (x >= f->min && x <= f->max) added.push_back(x);
        }
        if (added.empty()) {
          out.moves.push_back(d.name + ": its " + side + " bound " + number(upper ? v.back() : v.front()) +
                              " is the parameter's accepted limit");
          continue;
        }
        nlohmann::json values = dim.contains("values") ? dim["values"] : nlohmann::json(d.values);
        for (double x : added) values.push_back(x);
        std::vector<double> all = values.get<std::vector<double>>();
        std::sort(all.begin(), all.end());
        dim = {{"name", d.name}, {"values", all}};
        out.moves.push_back(d.name + ": " + side + " bound " + number(upper ? v.back() : v.front()) + " -> " +
                            number(added.back()));
      } else {
        const double width = d.max - d.min;
        const double from = upper ? d.max : d.min;
        const double to = tidy(upper ? std::min(d.max + width, f->max) : std::max(d.min - width, f->min));
        if (to == from) {
          out.moves.push_back(d.name + ": its " + side + " bound " + number(from) +
                              " is the parameter's accepted limit");
          continue;
        }
        dim[upper ? "max" : "min"] = to;
        out.moves.push_back(d.name + ": " + side + " bound " + number(from) + " -> " + number(to));
      }
      moved = true;
    }
  }
  if (moved) {
    j["description"] = spec.description + (spec.description.empty() ? "" : " ") +
                       "(ranges grown past the bounds its answers lay on)";
    out.spec = j;
  }
  return out;
}

}  // namespace gaitsweep::search
