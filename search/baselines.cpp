#include "search/baselines.hpp"

#include <algorithm>

#include "engine/config_error.hpp"
#include "engine/presets.hpp"
#include "engine/records/run_record.hpp"
#include "engine/scenario_json.hpp"
#include "engine/scheduler.hpp"
#include "search/candidate.hpp"

namespace gaitsweep::search {
std::vector<Evaluated> evaluate_against_baselines(
    const sim::A1Model& model, const SearchSpec& spec,
    const std::vector<std::optional<engine::CandidateRow>>& best, const std::vector<std::string>& baselines,
    std::uint64_t replicates, int threads) {
  std::vector<Evaluated> out;
  std::vector<engine::Scenario> runs;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    std::vector<std::pair<Evaluated, engine::Scenario>> items;
    if (g < best.size() && best[g]) {
      Candidate c = candidate_of_row(spec, *best[g]);
      items.push_back({{g, "best candidate " + std::to_string(best[g]->candidate), true, {}, 0},
                       scenario_for(spec, base_scenario(spec, g), c)});
    }
    for (const std::string& name : baselines) {
      // "hand" is the gait's own variant (trot/grid-best -> trot/hand); a preset's name ("pronk",
      // "trot/hand") is that preset for every gait.
      const std::string preset = name.find('/') == std::string::npos
                                     ? engine::gait_variant(spec.gaits[g], name).value_or(name)
                                     : name;
      engine::Scenario s;
      nlohmann::json base = spec.base;
      base["preset"] = preset;
      engine::apply_scenario_json(s, base, "--baseline " + preset);
      items.push_back({{g, preset, false, {}, 0}, s});
    }
    for (auto& [e, s] : items) {
      for (std::uint64_t k = 0; k < replicates; ++k) {
        engine::Scenario r = s;
        r.replicate = engine::kFreshReplicates + k;
        runs.push_back(r);
      }
      out.push_back(e);
    }
  }
  const std::vector<engine::RunResult> results = engine::Scheduler(threads).run_batch(model, runs);
  for (std::size_t i = 0; i < out.size(); ++i) {
    std::vector<double> objectives;
    std::vector<bool> fell;
    double v = 0;
    for (std::uint64_t k = 0; k < replicates; ++k) {
      engine::RunRecord rec;
      rec.result = results[i * replicates + k];
      objectives.push_back(engine::replicate_objective(rec));
      fell.push_back(engine::replicate_fell(rec));
      v += rec.result.v_base / static_cast<double>(replicates);
    }
    out[i].stats = engine::replicate_stats(objectives, fell, spec.score);
    out[i].v_base_mean = v;
  }
  return out;
}

}  // namespace gaitsweep::search
