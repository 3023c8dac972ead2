#include "search/nsga2_sampler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "gaits/random.hpp"

namespace gaitsweep::search {
namespace {

// Simulated binary crossover of one variable in [0, 1] (Deb and Agrawal 1995, bounded as in Deb's NSGA-II
// code): two children spread around the parents by the distribution index eta.
std::pair<double, double> sbx(double a, double b, double eta, gaits::SplitMix64& rng) {
  if (std::abs(a - b) < 1e-14) return {a, b};
  const double y1 = std::min(a, b), y2 = std::max(a, b);
  const double u = rng.uniform01();
  const auto child = [&](double beta) {
    const double alpha = 2.0 - std::pow(beta, -(eta + 1.0));
    return u <= 1.0 / alpha ? std::pow(u * alpha, 1.0 / (eta + 1.0))
                            : std::pow(1.0 / (2.0 - u * alpha), 1.0 / (eta + 1.0));
  };
  const double beta_lo = 1.0 + 2.0 * y1 / (y2 - y1), beta_hi = 1.0 + 2.0 * (1.0 - y2) / (y2 - y1);
  const double c1 = 0.5 * ((y1 + y2) - child(beta_lo) * (y2 - y1));
  const double c2 = 0.5 * ((y1 + y2) + child(beta_hi) * (y2 - y1));
  return {std::clamp(c1, 0.0, 1.0), std::clamp(c2, 0.0, 1.0)};
}

// Polynomial mutation of one variable in [0, 1] (Deb and Goyal 1996, bounded).
double polynomial_mutation(double y, double eta, gaits::SplitMix64& rng) {
  const double u = rng.uniform01(), m = 1.0 / (eta + 1.0);
  double delta = 0;
  if (u < 0.5) {
    delta = std::pow(2.0 * u + (1.0 - 2.0 * u) * std::pow(1.0 - y, eta + 1.0), m) - 1.0;
  } else {
    delta = 1.0 - std::pow(2.0 * (1.0 - u) + 2.0 * (u - 0.5) * std::pow(y, eta + 1.0), m);
  }
  return std::clamp(y + delta, 0.0, 1.0);
}

}  // namespace

Nsga2Sampler::Nsga2Sampler(const SearchSpec& spec) : spec_(spec) {
  start_gait();
}

void Nsga2Sampler::told(const Candidate& c, const engine::RunRecord& r) {
  runs_[c.point_id].push_back(objective_sample(spec_, r));
}

void Nsga2Sampler::start_gait() {
  generation_ = 0;
  gaits::SplitMix64 rng(gaits::derive_seed(gaits::derive_seed(spec_.seed, gait_), 2000));
  population_.clear();
  for (std::uint64_t i = 0; i < spec_.nsga2->popsize; ++i) {
    Member m;
    for (std::size_t d = 0; d < spec_.dimensions.size(); ++d) m.x.push_back(rng.uniform01());
    population_.push_back(std::move(m));
  }
  queue_members(population_);
}

void Nsga2Sampler::queue_members(std::vector<Member>& members) {
  for (Member& m : members) {
    m.point = next_point_++;
    std::vector<double> values;
    for (std::size_t d = 0; d < spec_.dimensions.size(); ++d)
      values.push_back(spec_.dimensions[d].at_unit(m.x[d]));
    for (std::uint64_t r = 0; r < spec_.replicates; ++r) {
      Candidate c;
      c.point_id = m.point;
      c.gait_index = gait_;
      c.values = values;
      c.replicate = r;
      queue(std::move(c));
    }
  }
}

void Nsga2Sampler::select(std::vector<Member>& members) const {
  std::vector<Evaluation> evals;
  for (const Member& m : members) evals.push_back(m.eval);
  std::vector<Member> kept;
  const std::size_t keep = static_cast<std::size_t>(spec_.nsga2->popsize);
  const std::vector<std::vector<std::size_t>> fronts = non_dominated_fronts(evals);
  for (std::size_t rank = 0; rank < fronts.size() && kept.size() < keep; ++rank) {
    const std::vector<std::size_t>& front = fronts[rank];
    const std::vector<double> d = crowding_distances(evals, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), std::size_t{0});
    // Within the last front that fits only in part: the least crowded first (ties: the earlier member).
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] > d[b]; });
    for (std::size_t k = 0; k < order.size() && kept.size() < keep; ++k) {
      Member m = members[front[order[k]]];
      m.rank = rank;
      m.crowding = d[order[k]];
      kept.push_back(std::move(m));
    }
  }
  members = std::move(kept);
}

std::vector<Nsga2Sampler::Member> Nsga2Sampler::offspring() {
  gaits::SplitMix64 rng(gaits::derive_seed(gaits::derive_seed(spec_.seed, gait_), 2001 + generation_));
  const auto better = [](const Member& a, const Member& b) {
    return a.rank < b.rank || (a.rank == b.rank && a.crowding > b.crowding);
  };
  const auto tournament = [&]() -> const Member& {
    const auto n = static_cast<std::uint64_t>(population_.size());
    const Member& a = population_[rng.next() % n];
    const Member& b = population_[rng.next() % n];
    return better(b, a) ? b : a;
  };
  const std::size_t n = spec_.dimensions.size();
  const double mutation = 1.0 / static_cast<double>(std::max<std::size_t>(n, 1));
  std::vector<Member> children;
  while (children.size() < population_.size()) {
    const Member& p1 = tournament();
    const Member& p2 = tournament();
    Member c1, c2;
    c1.x = p1.x;
    c2.x = p2.x;
    if (rng.uniform01() < 0.9)  // crossover probability, Deb's default
      for (std::size_t d = 0; d < n; ++d)
        if (rng.uniform01() < 0.5)
          std::tie(c1.x[d], c2.x[d]) = sbx(p1.x[d], p2.x[d], spec_.nsga2->crossover_eta, rng);
    for (Member* c : {&c1, &c2})
      for (std::size_t d = 0; d < n; ++d)
        if (rng.uniform01() < mutation)
          c->x[d] = polynomial_mutation(c->x[d], spec_.nsga2->mutation_eta, rng);
    children.push_back(std::move(c1));
    children.push_back(std::move(c2));
  }
  return children;
}

void Nsga2Sampler::round_told() {
  std::vector<Member>& told = generation_ == 0 && children_.empty() ? population_ : children_;
  for (Member& m : told) {
    m.eval = evaluation_of(spec_, estimate_of(spec_, runs_.at(m.point)));
    runs_.erase(m.point);
  }
  if (&told == &children_) {
    population_.insert(population_.end(), children_.begin(), children_.end());
    children_.clear();
  }
  select(population_);
  if (generation_ < spec_.nsga2->generations) {
    ++generation_;
    children_ = offspring();
    queue_members(children_);
    return;
  }
  if (gait_ + 1 < spec_.gaits.size()) {
    ++gait_;
    start_gait();
    return;
  }
  finish();
}

}  // namespace gaitsweep::search
