#include "search/sweep.hpp"

#include <chrono>
#include <fstream>
#include <unordered_set>

#include "engine/config_error.hpp"
#include "engine/results_log.hpp"
#include "engine/run_result_json.hpp"
#include "engine/scheduler.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "sim/world_config.hpp"

namespace gaitsweep::search {
namespace {

nlohmann::json physics_record() {
  const sim::WorldConfig c;
  return {{"engine", "Bullet btMultiBody, double precision"},
          {"dt", c.dt},
          {"gravity", c.gravity},
          {"solver_iterations_default", c.solver.iterations},
          {"erp2", c.solver.erp2},
          {"friction_erp", c.solver.friction_erp},
          {"warmstarting_factor", c.solver.warmstarting_factor},
          {"residual_threshold", c.solver.residual_threshold},
          {"linear_slop", c.solver.linear_slop},
          {"robot_friction", c.robot_friction},
          {"torque_limit", c.torque_limit},
          {"self_collision", c.self_collision}};
}

}  // namespace

nlohmann::json search_record(const SearchSpec& spec, const Shard& shard, int threads) {
  return {{"spec", to_json(spec)},
          {"shard", shard.to_string()},
          {"total_runs", spec.total_runs()},
          {"shard_runs", shard_runs(spec, shard)},
          {"engine_version", "0.1.0"},
          {"physics", physics_record()},
          {"threads", threads}};
}

std::uint64_t shard_runs(const SearchSpec& spec, const Shard& shard) {
  const std::uint64_t n = spec.total_runs();
  return n / shard.count + (shard.index < n % shard.count ? 1 : 0);
}

SweepOutcome run_sweep(const sim::A1Model& model, const SearchSpec& spec, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  const engine::Scheduler scheduler(opt.threads);
  fs::create_directories(opt.out_dir);
  const fs::path record_path = opt.out_dir / "search.json";
  const nlohmann::json record = search_record(spec, opt.shard, scheduler.threads());
  if (fs::exists(record_path)) {
    std::ifstream in(record_path);
    const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
    if (old.is_discarded() || old.value("spec", nlohmann::json()) != record["spec"] ||
        old.value("shard", "") != record["shard"])
      throw engine::ConfigError(
          opt.out_dir.string() +
          " holds a different search (its search.json does not match this specification and "
          "shard); choose another --out or remove that folder");
  } else {
    std::ofstream out(record_path);
    out << record.dump(2) << '\n';
  }

  SweepOutcome outcome;
  SweepProgress& p = outcome.progress;
  p.total = shard_runs(spec, opt.shard);
  p.best.assign(spec.gaits.size(), std::nullopt);
  auto note_best = [&](std::size_t gait, const nlohmann::json& line) {
    if (line.value("status", "") == "failed" || !line["objective"].is_number()) return;
    const double v = line["objective"].get<double>();
    if (!p.best[gait] || v > *p.best[gait]) p.best[gait] = v;
  };

  const fs::path log_path = opt.out_dir / "results.jsonl";
  std::unordered_set<std::string> done;
  for (const nlohmann::json& line : engine::read_results_log(log_path, &outcome.torn_lines)) {
    if (!line.contains("run_id") || !line.contains("gait_index")) continue;
    if (!done.insert(line["run_id"].get<std::string>()).second) continue;
    const std::size_t g = line["gait_index"].get<std::size_t>();
    if (g < p.best.size()) note_best(g, line);
  }
  engine::ResultsLog log(log_path);

  const auto start = std::chrono::steady_clock::now();
  std::unique_ptr<Sampler> sampler = make_sampler(spec);
  std::vector<engine::Scenario> bases;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) bases.push_back(base_scenario(spec, g));
  const std::size_t batch_size =
      opt.batch_size ? opt.batch_size : 32 * static_cast<std::size_t>(scheduler.threads());
  std::vector<Candidate> batch;
  std::vector<engine::Scenario> scenarios;
  std::vector<std::string> ids;
  bool exhausted = false;
  while (!exhausted) {
    batch.clear();
    scenarios.clear();
    ids.clear();
    while (batch.size() < batch_size) {
      std::optional<Candidate> c = sampler->ask();
      if (!c) {
        exhausted = true;
        break;
      }
      if (!opt.shard.owns(c->index)) continue;
      engine::Scenario s = scenario_for(spec, bases[c->gait_index], *c);
      std::string id = run_id(s);
      if (done.count(id)) {
        ++p.done;
        ++p.resumed;
        continue;
      }
      batch.push_back(std::move(*c));
      scenarios.push_back(std::move(s));
      ids.push_back(std::move(id));
    }
    if (opt.stop && opt.stop->load()) {
      outcome.interrupted = true;
      break;
    }
    std::vector<bool> ran;
    const std::vector<engine::RunResult> results = scheduler.run_batch(model, scenarios, opt.stop, &ran);
    std::vector<std::string> lines;
    std::vector<nlohmann::json> told;
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (!ran[i]) {
        outcome.interrupted = true;
        continue;
      }
      nlohmann::json line = engine::to_json(results[i]);
      line["run_id"] = ids[i];
      line["index"] = batch[i].index;
      line["gait"] = spec.gaits[batch[i].gait_index];
      line["gait_index"] = batch[i].gait_index;
      line["point"] = point_json(spec, batch[i]);
      line["seed"] = scenarios[i].seed;
      lines.push_back(line.dump());
      note_best(batch[i].gait_index, line);
      told.push_back(std::move(line));
      done.insert(ids[i]);
    }
    log.append(lines);
    for (std::size_t i = 0, k = 0; i < batch.size(); ++i)
      if (ran[i]) sampler->tell(batch[i], told[k++]);
    p.done += lines.size();
    p.ran += lines.size();
    p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (opt.on_progress) opt.on_progress(p);
    if (outcome.interrupted) break;
  }
  p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace gaitsweep::search
