#include "search/sweep.hpp"

#include <chrono>
#include <cstdint>
#include <fstream>
#include <set>
#include <unordered_map>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/folder_lock.hpp"
#include "engine/json_input.hpp"
#include "engine/results_log.hpp"
#include "engine/run_record.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "sim/world_factory.hpp"

#ifndef GAITSWEEP_VERSION
#define GAITSWEEP_VERSION "unknown"
#endif

namespace gaitsweep::search {
namespace {

// What each backend the search uses simulates with: the settings of a world built for gait 0's base.
nlohmann::json physics_record(const SearchSpec& spec) {
  std::set<std::string> backends;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g)
    backends.insert(std::string(sim::to_string(base_scenario(spec, g).backend)));
  for (const Dimension& d : spec.dimensions)
    if (d.name == "backend")
      for (const nlohmann::json& l : d.labels) backends.insert(l.get<std::string>());
  nlohmann::json out = nlohmann::json::array();
  const sim::A1Model model = sim::default_a1_model();
  for (const std::string& b : backends) {
    engine::Scenario s = base_scenario(spec, 0);
    s.backend = sim::backend_from_string(b);
    if (!sim::backend_available(s.backend)) {
      out.push_back({{"backend", b}, {"available", false}});
      continue;
    }
    const sim::PhysicsInfo info = sim::make_world(s.backend, model, engine::world_config(s))->info();
    nlohmann::json settings = nlohmann::json::object();
    for (const auto& [k, v] : info.settings) settings[k] = v;
    out.push_back({{"backend", info.backend},
                   {"engine", info.engine},
                   {"version", info.version},
                   {"settings", settings}});
  }
  return out;
}

}  // namespace

nlohmann::json search_record(const SearchSpec& spec, const Shard& shard, int threads) {
  const std::optional<std::uint64_t> total = spec.total_runs(), mine = shard_runs(spec, shard);
  return {{"spec", to_json(spec)},
          {"shard", shard.to_string()},
          {"total_runs", total ? nlohmann::json(*total) : nlohmann::json(nullptr)},
          {"shard_runs", mine ? nlohmann::json(*mine) : nlohmann::json(nullptr)},
          {"engine_version", GAITSWEEP_VERSION},
          {"physics", physics_record(spec)},
          {"threads", threads}};
}

std::optional<std::uint64_t> shard_runs(const SearchSpec& spec, const Shard& shard) {
  const std::optional<std::uint64_t> total = spec.total_runs();
  if (!total) return std::nullopt;
  const std::uint64_t n = *total;
  return n / shard.count + (shard.index < n % shard.count ? 1 : 0);
}

SweepOutcome run_sweep(const sim::A1Model& model, const SearchSpec& spec, const SweepOptions& opt) {
  engine::LocalExecutor executor(model, opt.threads);
  return run_sweep(spec, executor, opt);
}

SweepOutcome run_sweep(const SearchSpec& spec, engine::Executor& executor, const SweepOptions& opt) {
  namespace fs = std::filesystem;
  std::unique_ptr<Sampler> sampler = opt.sampler ? opt.sampler(spec) : make_sampler(spec);
  if (sampler->adaptive() && opt.shard.count > 1)
    throw engine::ConfigError("--shard " + opt.shard.to_string() +
                              ": this sampler adapts to every result, so its search cannot be split into "
                              "independent shards; run it in one process (--shard 0/1)");
  fs::create_directories(opt.out_dir);
  const engine::FolderLock lock(opt.out_dir);  // one search per folder at a time
  const fs::path record_path = opt.out_dir / "search.json";
  const nlohmann::json spec_json = to_json(spec);
  if (fs::exists(record_path)) {
    const std::optional<nlohmann::json> old_record =
        engine::try_parse_json(engine::read_file(record_path, "search record"));
    const nlohmann::json old = old_record.value_or(nlohmann::json());
    if (!old.is_object() || old.value("spec", nlohmann::json()) != spec_json ||
        old.value("shard", "") != opt.shard.to_string())
      throw engine::ConfigError(
          opt.out_dir.string() +
          " holds a different search (its search.json does not match this specification and "
          "shard); choose another --out or remove that folder");
  } else {
    engine::write_file(record_path, search_record(spec, opt.shard, executor.workers()).dump(2) + '\n');
  }

  SweepOutcome outcome;
  SweepProgress& p = outcome.progress;
  p.total = shard_runs(spec, opt.shard);
  engine::BestPerGait best(spec.gaits.size());
  auto note = [&](const engine::RunRecord& r) {
    best.offer(r);
    if (r.gait_index < spec.gaits.size()) {
      const std::optional<engine::RunRecord>& b = best.best(r.gait_index);
      if (b) p.best[r.gait_index] = b->result.objective;
    }
  };
  p.best.assign(spec.gaits.size(), std::nullopt);

  // The log's runs by id: their records for an adaptive sampler (it is told them again), ids only otherwise.
  const fs::path log_path = opt.out_dir / "results.jsonl";
  std::unordered_map<std::string, std::optional<engine::RunRecord>> logged;
  const engine::LogScan scan = engine::for_each_record(log_path, [&](const engine::RunRecord& r) {
    if (logged.count(r.run_id)) return;
    logged.emplace(r.run_id, sampler->adaptive() ? std::optional<engine::RunRecord>(r) : std::nullopt);
    note(r);
  });
  outcome.torn_lines = scan.torn;
  outcome.rejected = scan.rejected;
  engine::ResultsLog log(log_path);

  const auto start = std::chrono::steady_clock::now();
  std::vector<engine::Scenario> bases;
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) bases.push_back(base_scenario(spec, g));
  const std::size_t batch_size =
      opt.batch_size ? opt.batch_size : 32 * static_cast<std::size_t>(executor.workers());

  struct Entry {
    Candidate candidate;
    engine::Scenario scenario;
    std::string id;
    std::optional<engine::RunRecord> record;  // known (from the log) or, after the run, new
    bool from_log = false;
    std::size_t same_as = SIZE_MAX;  // an earlier entry of this batch with the same run id
  };
  std::uint64_t last_index = 0;
  bool any = false;
  for (;;) {
    std::vector<Entry> batch;
    std::unordered_map<std::string, std::size_t> in_batch;
    std::size_t to_run = 0;
    while (to_run < batch_size) {
      std::optional<Candidate> c = sampler->ask();
      if (!c) break;
      if (any && c->index <= last_index)
        throw std::logic_error("sampler: candidate indices must increase (got " + std::to_string(c->index) +
                               " after " + std::to_string(last_index) + ")");
      any = true;
      last_index = c->index;
      if (!opt.shard.owns(c->index)) continue;
      Entry e{std::move(*c), {}, {}, std::nullopt, false};
      e.scenario = scenario_for(spec, bases[e.candidate.gait_index], e.candidate);
      e.id = run_id(e.scenario);
      if (const auto it = logged.find(e.id); it != logged.end()) {
        e.from_log = true;
        e.record = it->second;
        ++p.done;
        ++p.resumed;
      } else if (const auto first = in_batch.find(e.id); first != in_batch.end()) {
        // The same run twice (repeated grid values, a random draw that repeats): it runs and is logged once,
        // whatever the batch size, and both candidates are told its record.
        e.same_as = first->second;
      } else {
        in_batch.emplace(e.id, batch.size());
        ++to_run;
      }
      batch.push_back(std::move(e));
    }
    if (batch.empty()) {
      if (!sampler->exhausted())
        throw std::logic_error(
            "sampler: ask() gave nothing, nothing is outstanding, and it is not exhausted");
      break;
    }
    if (opt.stop && opt.stop->load()) {
      outcome.interrupted = true;
      break;
    }
    std::vector<engine::Scenario> scenarios;
    for (const Entry& e : batch)
      if (!e.from_log && e.same_as == SIZE_MAX) scenarios.push_back(e.scenario);
    std::vector<std::optional<engine::RunResult>> results = executor.run(scenarios, opt.stop);
    std::vector<std::string> lines;
    for (std::size_t i = 0, k = 0; i < batch.size(); ++i) {
      Entry& e = batch[i];
      if (e.from_log || e.same_as != SIZE_MAX) continue;
      std::optional<engine::RunResult>& r = results[k++];
      if (!r) {
        outcome.interrupted = true;
        continue;
      }
      engine::RunRecord rec;
      rec.run_id = e.id;
      rec.index = e.candidate.index;
      rec.gait = spec.gaits[e.candidate.gait_index];
      rec.gait_index = e.candidate.gait_index;
      const nlohmann::json point = point_json(spec, e.candidate);
      for (const auto& [key, v] : point.items()) rec.point.emplace_back(key, v);
      rec.seed = e.scenario.seed;
      rec.candidate = e.candidate.point;
      rec.replicate = e.candidate.replicate;
      rec.rung = e.candidate.rung;
      rec.result = std::move(*r);
      lines.push_back(engine::to_json(rec).dump());
      note(rec);
      logged.emplace(e.id, sampler->adaptive() ? std::optional<engine::RunRecord>(rec) : std::nullopt);
      e.record = std::move(rec);
    }
    log.append(lines);
    for (Entry& e : batch)
      if (e.same_as != SIZE_MAX) {
        e.record = batch[e.same_as].record;
        if (e.record) ++p.done;
      }
    p.done += lines.size();
    p.ran += lines.size();
    p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (opt.on_progress) opt.on_progress(p);
    if (outcome.interrupted) break;
    // Tell in candidate order, logged and new alike: the sequence an uninterrupted search tells.
    if (sampler->adaptive())
      for (const Entry& e : batch) sampler->tell(e.candidate, *e.record);
  }
  p.elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return outcome;
}

}  // namespace gaitsweep::search
