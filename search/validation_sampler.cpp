#include "search/validation_sampler.hpp"

#include <algorithm>
#include <set>

namespace gaitsweep::search {

ValidationSampler::ValidationSampler(const SearchSpec& spec, std::unique_ptr<Sampler> search)
    : spec_(spec), search_(std::move(search)), told_(spec.gaits), contenders_(spec.gaits.size()) {}

std::optional<Candidate> ValidationSampler::ask() {
  if (!validating_) {
    if (std::optional<Candidate> c = search_->ask()) {
      next_index_ = std::max(next_index_, c->index + 1);
      ++search_outstanding_;
      return c;
    }
    if (!search_->exhausted() || search_outstanding_ > 0) return std::nullopt;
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
  if (!validating_) {
    search_->tell(c, r);
    told_.add(r);
    --search_outstanding_;
    if (search_outstanding_ == 0 && search_->exhausted()) start();
    return;
  }
  for (Entry& e : contenders_[c.gait_index])
    if (e.candidate.point_id == c.point_id) {
      e.runs.objectives.push_back(engine::replicate_objective(r));
      e.runs.falls += engine::replicate_fell(r) ? 1 : 0;
    }
  --outstanding_;
  if (outstanding_ == 0 && queue_.empty() && !done_) round_told();
}

void ValidationSampler::start() {
  validating_ = true;
  const ValidateSpec& v = *spec_.validate;
  const std::vector<engine::CandidateRow> rows = told_.rows(spec_.score);
  bool any = false;
  for (std::size_t g = 0; g < spec_.gaits.size(); ++g) {
    std::set<std::uint64_t> taken;
    for (const engine::CandidateRow& row : engine::ranked_candidates(rows, g)) {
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
  for (const std::vector<Entry>& gait : contenders_)
    for (const Entry& e : gait)
      for (std::uint64_t k = from; e.racing && k < to; ++k) {
        Candidate c = e.candidate;
        c.replicate = engine::kFreshReplicates + k;
        queue_.push_back(std::move(c));
      }
}

void ValidationSampler::round_told() {
  const ValidateSpec& v = *spec_.validate;
  bool contested = false;
  for (std::vector<Entry>& gait : contenders_) {
    // The contenders still racing have replicates_ runs; those the leader beats stop at that.
    std::vector<engine::Contender> racing;
    std::vector<Entry*> who;
    for (Entry& e : gait)
      if (e.racing) {
        racing.push_back(e.runs);
        who.push_back(&e);
      }
    if (racing.empty()) continue;
    std::size_t beaten = 0;
    for (std::size_t i : engine::beaten_by_leader(racing, v.confidence)) {
      who[i]->racing = false;
      ++beaten;
    }
    contested = contested || racing.size() - beaten > 1;
  }
  if (!contested || replicates_ >= v.max_replicates) {
    done_ = true;
    return;
  }
  const std::uint64_t next = std::min(2 * replicates_, v.max_replicates);
  queue_replicates(replicates_, next);
  replicates_ = next;
}

}  // namespace gaitsweep::search
