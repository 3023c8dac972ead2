#include "search/validation_sampler.hpp"

#include <algorithm>
#include <set>

#include "search/refine_sampler.hpp"
#include "search/shrinkage.hpp"

namespace gaitsweep::search {

ValidationSampler::ValidationSampler(const SearchSpec& spec, std::unique_ptr<Sampler> search)
    : spec_(spec),
      search_(std::move(search)),
      told_(spec.gaits),
      contenders_(spec.gaits.size()),
      settled_(spec.gaits.size(), false),
      spent_steps_(spec.gaits.size(), 0) {
  if (spec.validate->budget > 0)
    for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
      const engine::Scenario base = base_scenario(spec, g);
      step_in_runs_.push_back(base.dt / base.duration);
    }
}

std::optional<Candidate> ValidationSampler::ask() {
  if (!validating_) {
    if (std::optional<Candidate> c = search_.ask()) return c;
    if (!search_.over()) return std::nullopt;
    start();  // a search that gave nothing at all
  }
  if (queue_.empty()) return std::nullopt;
  Candidate c = std::move(queue_.front());
  queue_.pop_front();
  c.index = next_index_++;
  ++outstanding_;
  return c;
}

void ValidationSampler::tell(const Candidate& c, const engine::RunRecord& r) {
  // Whole steps, summed exactly: the budget's verdict does not depend on the order runs are told in.
  // A run continued from an earlier rung's end state counts only the steps it simulated.
  if (!step_in_runs_.empty())
    spent_steps_[c.gait_index] +=
        static_cast<std::uint64_t>(std::max(0L, r.result.steps - r.result.continued_steps));
  if (!validating_) {
    told_.add(r);
    if (spec_.refine && spec_.refine->split_falls && !engine::is_validation_run(r))
      split_[{r.gait_index, r.candidate, r.rung.value_or(-1.0)}][r.replicate] = {
          engine::replicate_objective(r), engine::replicate_ended_by_fall(r)};
    if (search_.tell(c, r)) start();
    return;
  }
  for (Entry& e : contenders_[c.gait_index])
    if (e.candidate.point_id == c.point_id) {
      const bool holdout = c.replicate >= engine::kHoldoutReplicates;
      (holdout ? e.runs.holdout : e.runs.objectives).push_back(engine::replicate_objective(r));
      (holdout ? e.runs.holdout_falls : e.runs.falls) += engine::replicate_fell(r) ? 1 : 0;
      (holdout ? e.runs.holdout_ended : e.runs.ended).push_back(engine::replicate_ended_by_fall(r));
    }
  --outstanding_;
  if (outstanding_ == 0 && queue_.empty() && !done_) round_told();
}

std::vector<engine::CandidateRow> ValidationSampler::contender_order(
    const std::vector<engine::CandidateRow>& rows, std::size_t gait) const {
  std::vector<engine::CandidateRow> ranked = engine::ranked_candidates(rows, gait);
  if (!spec_.refine) return ranked;
  // After a refinement the points ran from 1 to its last round's replicates: ranked by their shrunk means
  // (search/shrinkage.hpp), a refined finalist whose mean fell is not taken before a better-measured point.
  // With refine.pool, by the means shrunk towards their neighbourhood (with split_falls, the falls told
  // apart), as the refinement ranked them.
  std::vector<RankingRuns> s;
  std::vector<std::vector<double>> values;
  for (const engine::CandidateRow& r : ranked) {
    RankingRuns& x = s.emplace_back();
    x.all = {.runs = r.stats.runs, .mean = r.stats.mean, .std_dev = r.stats.std_dev};
    if (const auto it = split_.find({r.gait_index, r.candidate, r.rung.value_or(-1.0)}); it != split_.end())
      x.split = ranking_runs(it->second).split;
    values.push_back(spec_.refine->pool ? candidate_of_row(spec_, r).values : std::vector<double>{});
  }
  const std::vector<double> m = ranking_means(spec_, values, s);
  std::vector<std::size_t> order(ranked.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (m[a] != m[b]) return m[a] > m[b];
    return ranked[a].candidate < ranked[b].candidate;
  });
  std::vector<engine::CandidateRow> out;
  for (std::size_t i : order) out.push_back(ranked[i]);
  return out;
}

void ValidationSampler::start() {
  validating_ = true;
  next_index_ = search_.next_index();
  const ValidateSpec& v = *spec_.validate;
  const std::vector<engine::CandidateRow> rows = told_.rows(spec_.score);
  search_points_.assign(spec_.gaits.size(), 0);
  std::set<std::pair<std::size_t, std::uint64_t>> points;
  for (const engine::CandidateRow& row : rows)
    if (points.insert({row.gait_index, row.candidate}).second) ++search_points_[row.gait_index];
  bool any = false;
  for (std::size_t g = 0; g < spec_.gaits.size(); ++g) {
    std::set<std::uint64_t> taken;
    for (const engine::CandidateRow& row : contender_order(rows, g)) {
      if (taken.size() == v.top) break;
      if (!taken.insert(row.candidate).second) continue;  // the same point at an earlier rung
      Entry e;
      e.candidate = candidate_of_row(spec_, row);
      e.runs.point = row.candidate;
      contenders_[g].push_back(std::move(e));
    }
    if (const std::optional<engine::Scenario> inc = incumbent_scenario(spec_, g)) {
      Entry e;
      e.candidate.gait_index = g;
      e.candidate.point_id = engine::incumbent_point(g);
      e.candidate.incumbent = true;
      e.candidate.values = coordinates_of(spec_, *inc);
      e.runs.point = e.candidate.point_id;
      e.runs.incumbent = true;
      contenders_[g].push_back(std::move(e));
    }
    any = any || !contenders_[g].empty();
  }
  if (!any) {
    done_ = true;
    return;
  }
  replicates_ = v.replicates;
  queue_replicates(0, replicates_);
}

void ValidationSampler::queue_replicates(std::uint64_t from, std::uint64_t to) {
  for (std::size_t g = 0; g < contenders_.size(); ++g)
    for (const Entry& e : contenders_[g])
      for (std::uint64_t k = from; e.racing && !settled_[g] && k < to; ++k) {
        Candidate c = e.candidate;
        c.replicate = engine::kFreshReplicates + k;
        queue_.push_back(std::move(c));
      }
}

engine::ValidationRules ValidationSampler::rules() const {
  const ValidateSpec& v = *spec_.validate;
  return {.confidence = v.confidence,
          .tolerance = v.tolerance,
          .best_estimate = v.choose == ChooseKind::best_estimate};
}

bool ValidationSampler::over_budget(std::size_t g, std::uint64_t added) const {
  const ValidateSpec& v = *spec_.validate;
  if (v.budget <= 0) return false;
  bool incumbent = false;
  for (const Entry& e : contenders_[g]) incumbent = incumbent || e.candidate.incumbent;
  const double runs = static_cast<double>(spent_steps_[g]) * step_in_runs_[g] +
                      static_cast<double>(added + v.holdout * (incumbent ? 2 : 1));
  return runs > v.budget * static_cast<double>(search_points_[g]);
}

void ValidationSampler::queue_holdout() {
  holdout_ = true;
  const std::uint64_t n = spec_.validate->holdout;
  for (std::vector<Entry>& gait : contenders_) {
    if (gait.empty()) continue;
    std::vector<engine::Contender> all;
    for (const Entry& e : gait) all.push_back(e.runs);
    const engine::ValidationVerdict verdict = engine::validation_verdict(all, rules());
    for (std::size_t i = 0; i < gait.size(); ++i) {
      if (i != verdict.recommended && (!verdict.incumbent || i != *verdict.incumbent)) continue;
      for (std::uint64_t k = 0; k < n; ++k) {
        Candidate c = gait[i].candidate;
        c.replicate = engine::kHoldoutReplicates + k;
        queue_.push_back(std::move(c));
      }
    }
  }
  if (queue_.empty()) done_ = true;
}

void ValidationSampler::round_told() {
  if (holdout_) {
    done_ = true;
    return;
  }
  const ValidateSpec& v = *spec_.validate;
  bool contested = false;
  for (std::size_t g = 0; g < contenders_.size(); ++g) {
    if (settled_[g]) continue;
    // The contenders still racing have replicates_ runs; those the leader beats stop at that.
    std::vector<engine::Contender> racing;
    std::vector<Entry*> who;
    for (Entry& e : contenders_[g])
      if (e.racing) {
        racing.push_back(e.runs);
        who.push_back(&e);
      }
    if (racing.empty()) continue;
    const std::vector<std::size_t> dropped = engine::dropped_by_leader(racing, rules());
    for (std::size_t i : dropped) who[i]->racing = false;
    if (racing.size() - dropped.size() <= 1) continue;
    if (v.futility) {
      std::vector<engine::Contender> left;
      for (std::size_t i = 0; i < racing.size(); ++i)
        if (!std::binary_search(dropped.begin(), dropped.end(), i)) left.push_back(racing[i]);
      if (engine::undecidable_within(left, rules(), v.max_replicates)) {
        settled_[g] = true;
        continue;
      }
    }
    const std::uint64_t next = std::min(2 * replicates_, v.max_replicates);
    if (next > replicates_ && over_budget(g, (racing.size() - dropped.size()) * (next - replicates_))) {
      settled_[g] = true;
      continue;
    }
    contested = true;
  }
  if (!contested || replicates_ >= v.max_replicates) {
    if (v.holdout > 0) {
      queue_holdout();
    } else {
      done_ = true;
    }
    return;
  }
  const std::uint64_t next = std::min(2 * replicates_, v.max_replicates);
  queue_replicates(replicates_, next);
  replicates_ = next;
}

}  // namespace gaitsweep::search
