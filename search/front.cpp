#include "search/front.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "engine/records/atlas_cell.hpp"
#include "engine/records/replicate_stats.hpp"
#include "engine/records/results_log.hpp"
#include "engine/records/validation.hpp"
#include "engine/run_result_fields.hpp"
#include "search/record_filter.hpp"

namespace gaitsweep::search {
namespace {

// Mean and standard error of the values present.
std::pair<std::optional<double>, std::optional<double>> mean_and_error(const std::vector<double>& v) {
  if (v.empty()) return {};
  const double n = static_cast<double>(v.size());
  const double mean = std::accumulate(v.begin(), v.end(), 0.0) / n;
  if (v.size() < 2) return {mean, std::nullopt};
  double ss = 0;
  for (double x : v) ss += (x - mean) * (x - mean);
  return {mean, std::sqrt(ss / (n - 1) / n)};
}

std::string bound_text(double v) {
  std::string s = nlohmann::json(v).dump();
  return s;
}

}  // namespace

ObjectiveSample objective_sample(const SearchSpec& spec, const engine::RunRecord& r) {
  ObjectiveSample s;
  s.fell = engine::replicate_fell(r);
  for (const ObjectiveSpec& o : spec.objectives)
    s.objectives.push_back(engine::metric_value(r.result, o.metric));
  for (const ConstraintSpec& c : spec.constraints)
    s.constraints.push_back(c.metric == "fall_rate" ? std::nullopt
                                                    : engine::metric_value(r.result, c.metric));
  return s;
}

engine::FrontEstimate estimate_of(const SearchSpec& spec, const std::vector<ObjectiveSample>& runs) {
  engine::FrontEstimate e;
  e.runs = static_cast<int>(runs.size());
  for (const ObjectiveSample& s : runs) (s.fell ? e.falls : e.measured) += 1;
  // The objectives and the metric constraints are over the runs that did not fall, as the atlas's are: a
  // fallen run's speed and cost are those of a run cut short. The fall rate is its own constraint.
  const auto over_measured = [&](auto value_of) {
    std::vector<double> v;
    for (const ObjectiveSample& s : runs)
      if (!s.fell)
        if (const std::optional<double> x = value_of(s)) v.push_back(*x);
    return mean_and_error(v);
  };
  bool measured_all = true;
  for (std::size_t k = 0; k < spec.objectives.size(); ++k) {
    const auto [m, se] = over_measured([k](const ObjectiveSample& s) { return s.objectives[k]; });
    e.mean.push_back(m);
    e.std_error.push_back(se);
    measured_all = measured_all && m.has_value();
  }
  for (std::size_t k = 0; k < spec.constraints.size(); ++k) {
    const ConstraintSpec& c = spec.constraints[k];
    const std::optional<double> value =
        c.metric == "fall_rate"
            ? std::optional<double>(e.fall_rate())
            : over_measured([k](const ObjectiveSample& s) { return s.constraints[k]; }).first;
    e.constraint_value.push_back(value);
    if (!value) {
      e.violation += 1.0;
      continue;
    }
    // Each excess relative to its bound's size (at least 1), so that no unit outweighs another.
    if (c.min && *value < *c.min) e.violation += (*c.min - *value) / std::max(1.0, std::abs(*c.min));
    if (c.max && *value > *c.max) e.violation += (*value - *c.max) / std::max(1.0, std::abs(*c.max));
  }
  if (!measured_all) e.violation += 1.0;
  return e;
}

Evaluation evaluation_of(const SearchSpec& spec, const engine::FrontEstimate& e) {
  Evaluation v;
  v.violation = e.violation;
  for (std::size_t k = 0; k < spec.objectives.size(); ++k) {
    // An objective no run measured leaves the point infeasible; its value only has to be finite.
    const double m = e.mean[k].value_or(0.0);
    v.f.push_back(spec.objectives[k].goal == Goal::max ? -m : m);
  }
  return v;
}

std::vector<std::size_t> front_candidates(const SearchSpec& spec,
                                          const std::vector<engine::FrontEstimate>& screen) {
  std::vector<Evaluation> evals;
  for (const engine::FrontEstimate& e : screen) evals.push_back(evaluation_of(spec, e));
  std::vector<std::size_t> front;
  for (std::size_t i = 0; i < evals.size(); ++i) {
    if (evals[i].violation > 0) continue;
    bool beaten = false;
    for (std::size_t j = 0; j < evals.size() && !beaten; ++j)
      beaten = j != i && evals[j].violation == 0 && dominates(evals[j].f, evals[i].f);
    if (!beaten) front.push_back(i);
  }
  while (front.size() > spec.front.max_points) {
    const std::vector<double> d = crowding_distances(evals, front);
    std::size_t drop = 0;
    for (std::size_t k = 1; k < front.size(); ++k)
      if (d[k] <= d[drop]) drop = k;  // the later of equally crowded points
    front.erase(front.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  return front;
}

std::optional<std::vector<double>> reference_point(const SearchSpec& spec) {
  if (spec.objectives.empty()) return std::nullopt;
  std::vector<double> reference;
  for (const ObjectiveSpec& o : spec.objectives) {
    if (!o.reference) return std::nullopt;
    reference.push_back(o.goal == Goal::max ? -*o.reference : *o.reference);
  }
  return reference;
}

engine::Front front_of(const SearchSpec& spec, const std::vector<engine::RunRecord>& records) {
  engine::Front out;
  for (const ObjectiveSpec& o : spec.objectives)
    out.objectives.push_back({o.metric, o.goal == Goal::max, o.reference});
  for (const ConstraintSpec& c : spec.constraints) {
    std::string text;
    if (c.min && c.max && *c.min == *c.max) {
      text = c.metric + " = " + bound_text(*c.min);
    } else {
      if (c.min) text = bound_text(*c.min) + " <= ";
      text += c.metric;
      if (c.max) text += " <= " + bound_text(*c.max);
    }
    out.constraints.push_back(text);
  }
  out.validated = spec.front.validate;
  out.holdout = spec.front.validate ? spec.front.holdout : 0;
  out.confidence = spec.front.confidence;
  const double z = engine::normal_quantile(spec.front.confidence);

  struct PointRuns {
    const engine::RunRecord* first = nullptr;
    std::vector<ObjectiveSample> screen, fresh;
  };
  std::vector<std::map<std::uint64_t, PointRuns>> by_gait(spec.gaits.size());
  for (const engine::RunRecord& r : records) {
    if (r.gait_index >= spec.gaits.size()) continue;
    PointRuns& p = by_gait[r.gait_index][r.candidate];
    if (!p.first) p.first = &r;
    (engine::is_validation_run(r) ? p.fresh : p.screen).push_back(objective_sample(spec, r));
  }
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    engine::GaitFront gf;
    gf.gait = spec.gaits[g];
    std::vector<std::uint64_t> ids;
    std::vector<engine::FrontEstimate> screen;
    for (const auto& [id, p] : by_gait[g]) {
      if (p.screen.empty()) continue;
      ids.push_back(id);
      screen.push_back(estimate_of(spec, p.screen));
      if (screen.back().feasible()) {
        ++gf.feasible;
        std::vector<double> means;
        for (const auto& m : screen.back().mean) means.push_back(*m);
        gf.cloud.push_back(std::move(means));
      }
    }
    gf.screened = ids.size();
    for (std::size_t i : front_candidates(spec, screen)) {
      const PointRuns& p = by_gait[g].at(ids[i]);
      engine::FrontPoint fp;
      fp.candidate = ids[i];
      for (const Dimension& d : spec.dimensions)
        if (const std::optional<double> v = p.first->point_value(d.name)) fp.point.emplace_back(d.name, *v);
      fp.screen = screen[i];
      // Without a validation the front is the screen's own means (and their luck).
      fp.fresh = spec.front.validate ? estimate_of(spec, p.fresh) : screen[i];
      fp.status = fp.fresh.feasible() && fp.fresh.runs > 0 ? engine::FrontStatus::front
                                                           : engine::FrontStatus::infeasible;
      gf.points.push_back(std::move(fp));
    }
    // Statuses on the fresh means: dominated when a point that dominates it is better beyond the interval of
    // the difference in at least one objective, tied when none is.
    for (engine::FrontPoint& p : gf.points) {
      if (p.status == engine::FrontStatus::infeasible) continue;
      const Evaluation ep = evaluation_of(spec, p.fresh);
      for (const engine::FrontPoint& q : gf.points) {
        if (&q == &p || q.status == engine::FrontStatus::infeasible) continue;
        const Evaluation eq = evaluation_of(spec, q.fresh);
        if (!dominates(eq.f, ep.f)) continue;
        bool separated = false;
        for (std::size_t k = 0; k < ep.f.size(); ++k) {
          const double se =
              std::hypot(p.fresh.std_error[k].value_or(0.0), q.fresh.std_error[k].value_or(0.0));
          separated = separated || ep.f[k] - eq.f[k] > z * se;
        }
        if (separated || !p.dominated_by) {
          p.status = separated ? engine::FrontStatus::dominated : engine::FrontStatus::tied;
          p.dominated_by = q.candidate;
        }
        if (separated) break;
      }
    }
    if (const std::optional<std::vector<double>> reference = reference_point(spec)) {
      std::vector<std::vector<double>> feasible;
      for (const engine::FrontPoint& p : gf.points)
        if (p.status != engine::FrontStatus::infeasible) feasible.push_back(evaluation_of(spec, p.fresh).f);
      gf.hypervolume = hypervolume(feasible, *reference);
    }
    out.gaits.push_back(std::move(gf));
  }
  return out;
}

engine::Front read_front(const SearchSpec& spec, const std::filesystem::path& dir,
                         std::vector<std::string>* rejected) {
  std::vector<engine::RunRecord> records;
  engine::LogScan scan;
  (void)engine::for_each_record_sorted(
      dir / "results.jsonl", [&](const engine::RunRecord& r) { records.push_back(r); }, &scan,
      record_filter(spec));
  if (rejected) *rejected = scan.rejected;
  return front_of(spec, records);
}

}  // namespace gaitsweep::search
