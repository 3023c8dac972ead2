#include "search/batch_builder.hpp"

#include <stdexcept>
#include <unordered_map>

namespace gaitsweep::search {

std::vector<engine::Scenario> Batch::scenarios() const {
  std::vector<engine::Scenario> s;
  for (const BatchEntry& e : entries)
    if (e.runs()) s.push_back(e.scenario);
  return s;
}

BatchBuilder::BatchBuilder(const SearchSpec& spec, Sampler& sampler, const Shard& shard,
                           std::size_t batch_size)
    : spec_(spec), sampler_(sampler), shard_(shard), batch_size_(batch_size) {
  for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
    bases_.push_back(base_scenario(spec, g));
    incumbents_.push_back(incumbent_scenario(spec, g));
  }
}

Batch BatchBuilder::next(const SearchFolder& folder) {
  Batch batch;
  std::unordered_map<std::string, std::size_t> in_batch;
  std::size_t to_run = 0;
  while (to_run < batch_size_) {
    std::optional<Candidate> c = sampler_.ask();
    if (!c) break;
    if (last_index_ && c->index <= *last_index_)
      throw std::logic_error("sampler: candidate indices must increase (got " + std::to_string(c->index) +
                             " after " + std::to_string(*last_index_) + ")");
    last_index_ = c->index;
    if (!shard_.owns(c->index)) continue;
    BatchEntry e;
    e.candidate = std::move(*c);
    const std::size_t g = e.candidate.gait_index;
    if (e.candidate.incumbent && !incumbents_.at(g))
      throw std::logic_error("sampler: an incumbent candidate for a gait without one");
    e.scenario = scenario_for(spec_, e.candidate.incumbent ? *incumbents_[g] : bases_.at(g), e.candidate);
    e.run_id = e.candidate.incumbent ? incumbent_run_id(e.scenario) : run_id(e.scenario);
    const SearchFolder::Logged* logged = folder.find(e.run_id);
    if (!logged && e.candidate.incumbent) {
      // A folder written before incumbents had ids of their own holds its incumbent runs under run_id.
      const SearchFolder::Logged* earlier = folder.find(run_id(e.scenario));
      if (earlier && earlier->record && earlier->record->candidate == e.candidate.point_id) logged = earlier;
    }
    if (logged) {
      e.from_log = true;
      e.record = logged->record;
    } else if (const auto first = in_batch.find(e.run_id); first != in_batch.end()) {
      // Runs and is logged once, whatever the batch size; both candidates are told its record.
      e.same_as = first->second;
    } else {
      in_batch.emplace(e.run_id, batch.entries.size());
      ++to_run;
    }
    batch.entries.push_back(std::move(e));
  }
  if (batch.empty() && !sampler_.exhausted())
    throw std::logic_error("sampler: ask() gave nothing, nothing is outstanding, and it is not exhausted");
  return batch;
}

engine::RunRecord BatchBuilder::record_of(const BatchEntry& e, engine::RunResult result) const {
  engine::RunRecord rec;
  rec.run_id = e.run_id;
  rec.index = e.candidate.index;
  rec.gait = spec_.gaits[e.candidate.gait_index];
  rec.gait_index = e.candidate.gait_index;
  const nlohmann::json point = point_json(spec_, e.candidate);
  for (const auto& [key, v] : point.items()) rec.point.emplace_back(key, v);
  rec.seed = e.scenario.seed;
  rec.candidate = e.candidate.point_id;
  rec.replicate = e.candidate.replicate;
  rec.rung = e.candidate.rung;
  rec.result = std::move(result);
  return rec;
}

std::vector<engine::RunRecord> BatchBuilder::complete(Batch& batch,
                                                      std::vector<std::optional<engine::RunResult>> results,
                                                      bool* interrupted) const {
  std::vector<engine::RunRecord> fresh;
  std::size_t k = 0;
  for (BatchEntry& e : batch.entries) {
    if (!e.runs()) continue;
    std::optional<engine::RunResult>& r = results.at(k++);
    if (!r) {
      *interrupted = true;
      continue;
    }
    e.record = record_of(e, std::move(*r));
    fresh.push_back(*e.record);
  }
  for (BatchEntry& e : batch.entries)
    if (e.same_as) e.record = batch.entries[*e.same_as].record;
  return fresh;
}

}  // namespace gaitsweep::search
