#include "search/record_filter.hpp"

#include <algorithm>
#include <memory>
#include <string>

#include "engine/records/validation.hpp"
#include "search/candidate.hpp"
#include "search/refine_sampler.hpp"
#include "search/sampler.hpp"

namespace gaitsweep::search {

namespace {

std::string rung_text(const std::optional<double>& rung) {
  return rung ? ", rung " + nlohmann::json(*rung).dump() + " s" : "";
}

// An adaptive search's line: the candidate its fields name (point, candidate, replicate, rung), checked
// against what the sampler can ask, and the run id that candidate's scenario has.
std::optional<std::string> check_adaptive(const SearchSpec& spec, const IndexedSampler* points,
                                          const engine::Scenario& base,
                                          const std::optional<engine::Scenario>& incumbent,
                                          const engine::RunRecord& r) {
  const bool validation = engine::is_validation_run(r);
  Candidate c;
  c.incumbent = validation && r.candidate == engine::incumbent_point(r.gait_index);
  c.index = r.index;
  c.point_id = r.candidate;
  c.gait_index = r.gait_index;
  c.replicate = r.replicate;
  c.rung = r.rung;
  for (const Dimension& d : spec.dimensions) {
    const auto it =
        std::find_if(r.point.begin(), r.point.end(), [&](const auto& kv) { return kv.first == d.name; });
    if (it == r.point.end()) return "its point has no " + d.name;
    if (!d.labels.empty()) {
      const auto label = std::find(d.labels.begin(), d.labels.end(), it->second);
      if (label == d.labels.end()) return d.name + " = " + it->second.dump() + " is not one of this search's";
      c.values.push_back(static_cast<double>(label - d.labels.begin()));
    } else if (it->second.is_number()) {
      c.values.push_back(it->second.get<double>());
    } else {
      return d.name + " = " + it->second.dump() + " is not a number";
    }
  }
  if (validation && spec.multi_objective()) {
    if (!spec.front.validate)
      return "replicate " + std::to_string(r.replicate) + " of a validation in a front search without one";
    if (r.replicate - engine::kFreshReplicates >= spec.front.holdout)
      return "fresh replicate " + std::to_string(r.replicate - engine::kFreshReplicates) +
             " is past the front's holdout (" + std::to_string(spec.front.holdout) + ")";
  } else if (validation) {
    if (!spec.validate)
      return "replicate " + std::to_string(r.replicate) + " of a validation in a search without one";
    const std::uint64_t k = r.replicate - engine::kFreshReplicates;
    const bool holdout = r.replicate >= engine::kHoldoutReplicates &&
                         r.replicate - engine::kHoldoutReplicates < spec.validate->holdout;
    if (k >= spec.validate->max_replicates && !holdout)
      return "fresh replicate " + std::to_string(r.replicate - engine::kFreshReplicates) +
             " is outside this search's validation (" + std::to_string(spec.validate->max_replicates) + ")";
    if (r.rung) return "a validation run at rung " + nlohmann::json(*r.rung).dump() + " s";
    if (c.incumbent && !incumbent) return "an incumbent run in a search without an incumbent";
  }
  std::uint64_t replicates = spec.race ? spec.race->max_replicates : spec.replicates;
  if (spec.refine) replicates = std::max(replicates, spec.refine->replicates.back());
  if (spec.halving)
    for (std::size_t k = 0; k < spec.halving->durations.size(); ++k)
      replicates = std::max(replicates, rung_replicates(spec, k));
  if (!validation && r.replicate >= replicates)
    return "replicate " + std::to_string(r.replicate) + " is outside this search (" +
           std::to_string(replicates) + " per point)";
  if (spec.halving && !validation) {
    const std::vector<double>& rungs = spec.halving->durations;
    const auto rung = r.rung ? std::find(rungs.begin(), rungs.end(), *r.rung) : rungs.end();
    if (rung == rungs.end())
      return "rung" + (r.rung ? " " + nlohmann::json(*r.rung).dump() + " s" : std::string(" (none)")) +
             " is not one of this search's halving.durations";
    const std::uint64_t in_rung = rung_replicates(spec, static_cast<std::size_t>(rung - rungs.begin()));
    if (r.replicate >= in_rung)
      return "replicate " + std::to_string(r.replicate) + " is outside rung " +
             nlohmann::json(*r.rung).dump() + " s (" + std::to_string(in_rung) + " per point)";
  } else if (r.rung) {
    return "rung " + nlohmann::json(*r.rung).dump() + " s in a search without halving";
  }
  const bool refined = spec.refine && r.candidate >= kRefinePoints && !c.incumbent;
  if (points && !c.incumbent && !refined) {  // a fixed set (grid, random): the candidate is one of its points
    if (r.candidate >= points->points())
      return "candidate " + std::to_string(r.candidate) + " is outside this search (" +
             std::to_string(points->points()) + " points)";
    const Candidate p = points->point(r.candidate);
    if (p.gait_index != r.gait_index || p.values != c.values)
      return "candidate " + std::to_string(r.candidate) + " is another point than the line's " +
             point_json(spec, c).dump();
  }
  const engine::Scenario scenario = scenario_for(spec, c.incumbent ? *incumbent : base, c);
  const std::string id = c.incumbent ? incumbent_run_id(scenario) : run_id(scenario);
  // An incumbent's line of a folder written before incumbents had ids of their own carries run_id.
  if (id != r.run_id && !(c.incumbent && r.run_id == run_id(scenario)))
    return "run " + r.run_id + " (candidate " + std::to_string(r.candidate) + ", replicate " +
           std::to_string(r.replicate) + rung_text(r.rung) + ") is not this search's (its fields give " + id +
           ")";
  return std::nullopt;
}

}  // namespace

engine::RecordFilter record_filter(const SearchSpec& searched) {
  // The filter keeps its own copy: it outlives the caller's spec wherever it is stored.
  auto owned = std::make_shared<const SearchSpec>(searched);
  const SearchSpec& spec = *owned;
  std::shared_ptr<const Sampler> sampler = make_search_stage(spec);
  std::shared_ptr<const IndexedSampler> points = make_point_set(spec);
  auto bases = std::make_shared<std::vector<engine::Scenario>>();
  auto incumbents = std::make_shared<std::vector<std::optional<engine::Scenario>>>();
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    bases->push_back(base_scenario(spec, g));
    incumbents->push_back(incumbent_scenario(spec, g));
  }
  return [owned, sampler, points, bases,
          incumbents](const engine::RunRecord& r) -> std::optional<std::string> {
    const SearchSpec& spec = *owned;
    if (r.gait_index >= spec.gaits.size() || spec.gaits[r.gait_index] != r.gait)
      return "gait " + r.gait + " (index " + std::to_string(r.gait_index) + ") is not one of this search's";
    const auto* fixed = dynamic_cast<const IndexedSampler*>(sampler.get());
    if (!fixed || engine::is_validation_run(r))
      return check_adaptive(spec, points.get(), (*bases)[r.gait_index], (*incumbents)[r.gait_index], r);
    if (r.index >= fixed->count())
      return "index " + std::to_string(r.index) + " is outside this search (" +
             std::to_string(fixed->count()) + " runs)";
    const Candidate c = fixed->at(r.index);
    const std::string id = run_id(scenario_for(spec, (*bases)[c.gait_index], c));
    if (id != r.run_id)
      return "run " + r.run_id + " at index " + std::to_string(r.index) + " is not this search's (it gives " +
             id + ")";
    return std::nullopt;
  };
}

engine::SearchOutputsSpec outputs_spec(const SearchSpec& spec) {
  engine::SearchOutputsSpec out{.gaits = spec.gaits,
                                .dimensions = {},
                                .score = spec.score,
                                .replicated = spec.replicates > 1 || spec.adaptive(),
                                .filter = record_filter(spec),
                                .validation_confidence = std::nullopt,
                                .validation_rules = {},
                                .ranges = {},
                                .incumbents = {}};
  for (const Dimension& d : spec.dimensions) {
    out.dimensions.push_back(d.name);
    if (!d.labels.empty()) continue;
    if (d.discrete())
      out.ranges.push_back({.name = d.name,
                            .low = *std::min_element(d.values.begin(), d.values.end()),
                            .high = *std::max_element(d.values.begin(), d.values.end()),
                            .continuous = false});
    else
      out.ranges.push_back({.name = d.name, .low = d.min, .high = d.max, .continuous = true});
  }
  if (spec.validate) {
    out.validation_confidence = spec.validate->confidence;
    out.validation_rules = {.confidence = spec.validate->confidence,
                            .tolerance = spec.validate->tolerance,
                            .best_estimate = spec.validate->choose == ChooseKind::best_estimate};
    for (std::size_t g = 0; g < spec.gaits.size(); ++g)
      out.incumbents.push_back(incumbent_scenario(spec, g) ? incumbent_name(spec, g) : "");
  }
  return out;
}

}  // namespace gaitsweep::search
