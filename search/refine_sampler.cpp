#include "search/refine_sampler.hpp"

#include <algorithm>
#include <cmath>

#include "search/neighbourhood_shrinkage.hpp"
#include "search/shrinkage.hpp"

namespace gaitsweep::search {

std::uint64_t refine_keep(const RefineSpec& r, std::size_t round, std::uint64_t screened) {
  if (r.keep_share.empty()) return r.keep[round];
  // A share that is a whole count of these points (0.0375 x 800) stays that count despite its rounding.
  const double x = r.keep_share[round] * static_cast<double>(screened);
  const double n = std::abs(x - std::round(x)) < 1e-9 * std::max(1.0, x) ? std::round(x) : std::ceil(x);
  return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(n));
}

std::uint64_t refine_runs_at_most(const SearchSpec& spec) {
  if (!spec.refine) return 0;
  const RefineSpec& r = *spec.refine;
  const std::uint64_t screened = spec.points_per_gait().value_or(0);
  std::uint64_t n = 0;
  for (std::size_t k = 0; k < r.replicates.size(); ++k) n += refine_keep(r, k, screened) * r.replicates[k];
  const std::uint64_t per_poll = r.poll * (2 * spec.dimensions.size() + 1) * r.replicates[0];
  return n + (r.replicates.size() - 1) * per_poll;
}

RefineSampler::RefineSampler(const SearchSpec& spec, std::unique_ptr<Sampler> screen)
    : spec_(spec), screen_(std::move(screen)) {}

RefineSampler::Point& RefineSampler::point_of(const Candidate& c) {
  auto [it, added] = points_.try_emplace(Key{c.gait_index, c.values});
  if (added) {
    it->second.candidate = c;
    it->second.candidate.replicate = 0;
    it->second.candidate.rung.reset();
  }
  return it->second;
}

RefineSampler::Point& RefineSampler::new_or_known(const Candidate& c) {
  const bool known = points_.count(Key{c.gait_index, c.values}) > 0;
  Point& p = point_of(c);
  if (!known) p.candidate.point_id = next_point_++;
  return p;
}

std::optional<Candidate> RefineSampler::ask() {
  if (!refining_) {
    if (std::optional<Candidate> c = screen_.ask()) {
      Point& p = point_of(*c);
      p.asked = std::max(p.asked, c->replicate + 1);
      return c;
    }
    if (!screen_.over()) return std::nullopt;
    begin_refining();  // a screen that gave nothing at all
  }
  if (queue_.empty()) return std::nullopt;
  Candidate c = std::move(queue_.front());
  queue_.pop_front();
  c.index = next_index_++;
  ++outstanding_;
  return c;
}

void RefineSampler::tell(const Candidate& c, const engine::RunRecord& r) {
  Point& p = point_of(c);
  p.runs[c.replicate] = {engine::replicate_objective(r), engine::replicate_ended_by_fall(r)};
  if (!refining_) {
    if (screen_.tell(c, r)) begin_refining();
    return;
  }
  --outstanding_;
  if (outstanding_ == 0 && queue_.empty() && !done_) advance();
}

void RefineSampler::begin_refining() {
  refining_ = true;
  next_index_ = screen_.next_index();
  screened_.assign(spec_.gaits.size(), 0);
  for (const auto& [key, p] : points_)
    if (!p.runs.empty()) ++screened_[key.first];
  advance();
}

void RefineSampler::top_up(Point& p, std::uint64_t replicates) {
  for (; p.asked < replicates; ++p.asked) {
    Candidate c = p.candidate;
    c.replicate = p.asked;
    queue_.push_back(std::move(c));
  }
}

std::vector<double> scaled_coordinates(const std::vector<Dimension>& dims, const std::vector<double>& v) {
  std::vector<double> x;
  for (std::size_t d = 0; d < dims.size() && d < v.size(); ++d) {
    const Dimension& dim = dims[d];
    if (!dim.labels.empty()) {
      x.push_back(1e3 * v[d]);  // names have no distance: they never pool
      continue;
    }
    double lo = dim.min, hi = dim.max, at = v[d];
    if (dim.discrete()) {
      lo = *std::min_element(dim.values.begin(), dim.values.end());
      hi = *std::max_element(dim.values.begin(), dim.values.end());
    } else if (dim.log) {
      lo = std::log(lo);
      hi = std::log(hi);
      at = std::log(at);
    }
    x.push_back(hi > lo ? (at - lo) / (hi - lo) : 0.0);
  }
  return x;
}

RankingRuns ranking_runs(const std::vector<double>& objectives, const std::vector<bool>& ended) {
  RankingRuns out;
  out.all = summary_of(PointRuns{objectives});
  PointRuns walked;
  for (std::size_t k = 0; k < objectives.size(); ++k)
    if (k < ended.size() && ended[k]) {
      ++out.split.ended;
      out.split.ended_sum += objectives[k];
    } else {
      walked.objectives.push_back(objectives[k]);
    }
  out.split.walked = summary_of(walked);
  return out;
}

RankingRuns ranking_runs(const std::map<std::uint64_t, ToldRun>& runs) {
  std::vector<double> objectives;
  std::vector<bool> ended;
  for (const auto& [k, run] : runs) {
    objectives.push_back(run.objective);
    ended.push_back(run.ended);
  }
  return ranking_runs(objectives, ended);
}

std::vector<double> ranking_means(const SearchSpec& spec, const std::vector<std::vector<double>>& values,
                                  const std::vector<RankingRuns>& runs) {
  if (!spec.refine || !spec.refine->pool) {
    std::vector<PointSummary> all;
    for (const RankingRuns& r : runs) all.push_back(r.all);
    return shrunk_means(all);
  }
  if (spec.refine->split_falls) {
    std::vector<PlacedSplit> placed;
    for (std::size_t i = 0; i < runs.size() && i < values.size(); ++i)
      placed.push_back({.x = scaled_coordinates(spec.dimensions, values[i]), .runs = runs[i].split});
    return fall_split_means(placed).means;
  }
  std::vector<PlacedPoint> placed;
  for (std::size_t i = 0; i < runs.size() && i < values.size(); ++i)
    placed.push_back({.x = scaled_coordinates(spec.dimensions, values[i]), .runs = runs[i].all});
  return neighbourhood_means(placed).means;
}

std::vector<RefineSampler::Point*> RefineSampler::ranked(std::size_t gait, std::size_t min_runs) {
  std::vector<Point*> all;
  std::vector<std::vector<double>> values;
  std::vector<RankingRuns> summaries;
  for (auto& [key, p] : points_)
    if (key.first == gait && !p.runs.empty()) {
      all.push_back(&p);
      values.push_back(p.candidate.values);
      summaries.push_back(ranking_runs(p.runs));
    }
  const std::vector<double> m = ranking_means(spec_, values, summaries);
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i]->runs.size() >= min_runs) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (m[a] != m[b]) return m[a] > m[b];
    return all[a]->candidate.point_id < all[b]->candidate.point_id;
  });
  std::vector<Point*> out;
  for (std::size_t i : order) out.push_back(all[i]);
  return out;
}

std::optional<double> RefineSampler::moved(std::size_t dim, double v, int sign, double step) const {
  const Dimension& d = spec_.dimensions[dim];
  if (!d.labels.empty()) return std::nullopt;  // names have no order to move along
  if (d.discrete()) {
    std::vector<double> sorted = d.values;
    std::sort(sorted.begin(), sorted.end());
    const auto at = std::lower_bound(sorted.begin(), sorted.end(), v);
    if (at == sorted.end() || *at != v) return std::nullopt;
    const auto i = at - sorted.begin() + sign;
    if (i < 0 || i >= static_cast<std::ptrdiff_t>(sorted.size())) return std::nullopt;
    return sorted[static_cast<std::size_t>(i)];
  }
  double x = 0;
  if (d.log) {
    const double lo = std::log(d.min), hi = std::log(d.max);
    x = std::exp(std::clamp(std::log(v) + sign * step * (hi - lo), lo, hi));
    if (sign > 0 && std::log(v) + step * (hi - lo) >= hi) x = d.max;
    if (sign < 0 && std::log(v) - step * (hi - lo) <= lo) x = d.min;
  } else {
    x = std::clamp(v + sign * step * (d.max - d.min), d.min, d.max);  // onto the face, exactly
  }
  if (x == v) return std::nullopt;
  return x;
}

void RefineSampler::queue_poll() {
  polls_.clear();
  const RefineSpec& r = *spec_.refine;
  const std::uint64_t runs = r.replicates[0];
  const double step = r.step / std::pow(2.0, static_cast<double>(round_ - 1));
  for (std::size_t g = 0; g < spec_.gaits.size(); ++g) {
    const std::vector<Point*> best = ranked(g, runs);
    for (std::size_t k = 0; k < r.poll && k < best.size(); ++k) {
      const Candidate& centre = best[k]->candidate;
      Poll poll{.centre = {g, centre.values}, .moves = {}};
      for (std::size_t d = 0; d < spec_.dimensions.size(); ++d) {
        std::array<std::optional<Key>, 2> two;
        for (int s = 0; s < 2; ++s) {
          const std::optional<double> x = moved(d, centre.values[d], s == 0 ? -1 : 1, step);
          if (!x) continue;
          Candidate c = centre;
          c.values[d] = *x;
          top_up(new_or_known(c), runs);
          two[static_cast<std::size_t>(s)] = Key{g, c.values};
        }
        poll.moves.emplace_back(d, two);
      }
      polls_.push_back(std::move(poll));
    }
  }
}

void RefineSampler::queue_pattern() {
  const std::uint64_t runs = spec_.refine->replicates[0];
  auto mean_of = [&](const Key& k) {
    const Point& p = points_.at(k);
    double s = 0;
    for (const auto& [rep, v] : p.runs) s += v.objective;
    return p.runs.empty() ? -1e300 : s / static_cast<double>(p.runs.size());
  };
  for (const Poll& poll : polls_) {
    const double centre = mean_of(poll.centre);
    Candidate c = points_.at(poll.centre).candidate;
    std::size_t moves = 0;
    for (const auto& [d, two] : poll.moves) {
      std::optional<Key> best;
      double best_mean = centre;
      for (const std::optional<Key>& k : two)
        if (k && mean_of(*k) > best_mean) {
          best_mean = mean_of(*k);
          best = k;
        }
      if (!best) continue;
      c.values[d] = best->second[d];
      ++moves;
    }
    if (moves < 2) continue;  // one move is a poll point already
    top_up(new_or_known(c), runs);
  }
}

void RefineSampler::queue_keep() {
  const RefineSpec& r = *spec_.refine;
  for (std::size_t g = 0; g < spec_.gaits.size(); ++g) {
    const std::vector<Point*> best = ranked(g, 1);
    const std::uint64_t keep = refine_keep(r, round_, screened_[g]);
    for (std::size_t k = 0; k < keep && k < best.size(); ++k) top_up(*best[k], r.replicates[round_]);
  }
}

void RefineSampler::advance() {
  const RefineSpec& r = *spec_.refine;
  while (queue_.empty() && !done_) {
    switch (phase_) {
      case Phase::poll:
        queue_poll();
        phase_ = Phase::pattern;
        break;
      case Phase::pattern:
        queue_pattern();
        phase_ = Phase::keep;
        break;
      case Phase::keep:
        if (round_ >= r.replicates.size()) {
          done_ = true;
          break;
        }
        queue_keep();
        ++round_;
        phase_ = round_ < r.replicates.size() && r.poll > 0 ? Phase::poll : Phase::keep;
        break;
    }
  }
}

}  // namespace gaitsweep::search
