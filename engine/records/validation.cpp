#include "engine/records/validation.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <boost/math/distributions/students_t.hpp>

namespace gaitsweep::engine {
namespace {

// The two-sided Student-t quantile for n - 1 degrees of freedom (n >= 2).
double t_quantile(double confidence, std::size_t n) {
  const boost::math::students_t t(static_cast<double>(n - 1));
  return boost::math::quantile(t, 0.5 + 0.5 * confidence);
}

double mean_of(const std::vector<double>& x, std::size_t n) {
  double s = 0;
  for (std::size_t i = 0; i < n; ++i) s += x[i];
  return n ? s / static_cast<double>(n) : 0.0;
}

}  // namespace

MeanInterval mean_interval(const std::vector<double>& x, double confidence) {
  MeanInterval m;
  m.n = x.size();
  m.mean = mean_of(x, m.n);
  m.low = m.high = m.mean;
  if (m.n < 2) return m;
  double sq = 0;
  for (double v : x) sq += (v - m.mean) * (v - m.mean);
  m.std_error = std::sqrt(sq / static_cast<double>(m.n - 1) / static_cast<double>(m.n));
  const double half = t_quantile(confidence, m.n) * m.std_error;
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

MeanInterval paired_difference(const std::vector<double>& a, const std::vector<double>& b,
                               double confidence) {
  const std::size_t n = std::min(a.size(), b.size());
  std::vector<double> d(n);
  for (std::size_t i = 0; i < n; ++i) d[i] = a[i] - b[i];
  return mean_interval(d, confidence);
}

std::optional<ClaimFalls> claim_falls(const Contender& a, const std::vector<Contender>& all) {
  // The runs a fall ended, over every contender's fresh runs: their mean and spread.
  std::vector<double> ended;
  for (const Contender& c : all)
    for (const auto& [x, e] : {std::pair{&c.objectives, &c.ended}, std::pair{&c.holdout, &c.holdout_ended}})
      for (std::size_t i = 0; i < x->size() && i < e->size(); ++i)
        if ((*e)[i]) ended.push_back((*x)[i]);
  const std::size_t n = a.holdout.size();
  if (ended.empty() || n == 0 || a.holdout_ended.size() != n) return std::nullopt;
  ClaimFalls f;
  f.runs = n;
  f.ended = static_cast<std::size_t>(std::count(a.holdout_ended.begin(), a.holdout_ended.end(), true));
  f.weight =
      (static_cast<double>(f.ended) + 1) / (static_cast<double>(n) + 2);  // Laplace's rule of succession
  const MeanInterval m = mean_interval(ended, 0.95);
  f.fall_mean = m.mean;
  f.fall_std_error = m.std_error;
  return f;
}

MeanInterval holdout_claim(const Contender& a, const std::optional<ClaimFalls>& f, double confidence) {
  if (!f) return mean_interval(a.holdout, confidence);
  std::vector<double> stood;
  for (std::size_t i = 0; i < a.holdout.size(); ++i)
    if (!a.holdout_ended[i]) stood.push_back(a.holdout[i]);
  const MeanInterval s = stood.empty() ? MeanInterval{.n = 0,
                                                      .mean = f->fall_mean,
                                                      .std_error = f->fall_std_error,
                                                      .low = f->fall_mean,
                                                      .high = f->fall_mean}
                                       : mean_interval(stood, confidence);
  const double p = f->weight, n = static_cast<double>(f->runs);
  MeanInterval m;
  m.n = f->runs;
  m.mean = (1 - p) * s.mean + p * f->fall_mean;
  const double gap = s.mean - f->fall_mean;
  m.std_error = std::sqrt((1 - p) * (1 - p) * s.std_error * s.std_error +
                          p * p * f->fall_std_error * f->fall_std_error + gap * gap * p * (1 - p) / (n + 3));
  m.low = m.high = m.mean;
  if (m.n < 2) return m;
  const double half = t_quantile(confidence, m.n) * m.std_error;
  m.low = m.mean - half;
  m.high = m.mean + half;
  return m;
}

namespace {

std::size_t most_replicates(const std::vector<Contender>& c) {
  std::size_t n = 0;
  for (const Contender& x : c) n = std::max(n, x.objectives.size());
  return n;
}

// Whether a ranks before b among contenders with the same replicates: higher mean, then the incumbent, then
// the lower point.
bool ranks_before(const Contender& a, const Contender& b) {
  const double ma = mean_of(a.objectives, a.objectives.size()),
               mb = mean_of(b.objectives, b.objectives.size());
  if (ma != mb) return ma > mb;
  if (a.incumbent != b.incumbent) return a.incumbent;
  return a.point < b.point;
}

}  // namespace

std::size_t validation_leader(const std::vector<Contender>& c) {
  const std::size_t n = most_replicates(c);
  std::optional<std::size_t> best;
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].objectives.size() == n && (!best || ranks_before(c[i], c[*best]))) best = i;
  return best.value_or(0);
}

std::vector<std::size_t> beaten_by_leader(const std::vector<Contender>& c, double confidence) {
  std::vector<std::size_t> out;
  if (c.empty()) return out;
  const std::size_t n = most_replicates(c), leader = validation_leader(c);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (i != leader && c[i].objectives.size() == n &&
        paired_difference(c[leader].objectives, c[i].objectives, confidence).low > 0)
      out.push_back(i);
  return out;
}

bool equal_within(const Contender& a, const Contender& b, const ValidationRules& rules) {
  const std::size_t n = std::min(a.objectives.size(), b.objectives.size());
  if (rules.tolerance <= 0 || n < 2) return false;
  const double band =
      rules.tolerance * std::max(std::abs(mean_of(a.objectives, n)), std::abs(mean_of(b.objectives, n)));
  const MeanInterval d = paired_difference(a.objectives, b.objectives, rules.confidence);
  return d.low >= -band && d.high <= band;
}

bool beats(const Contender& a, const Contender& b, const ValidationRules& rules) {
  return paired_difference(a.objectives, b.objectives, rules.confidence).low > 0 &&
         !equal_within(a, b, rules);
}

std::vector<std::size_t> dropped_by_leader(const std::vector<Contender>& c, const ValidationRules& rules) {
  std::vector<std::size_t> out;
  if (c.empty()) return out;
  const std::size_t n = most_replicates(c), leader = validation_leader(c);
  bool leader_drops = false;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (i == leader || c[i].objectives.size() != n) continue;
    if (equal_within(c[leader], c[i], rules)) {
      if (c[i].incumbent && !rules.best_estimate)
        leader_drops = true;  // the preset stands against a contender it equals
      else
        out.push_back(i);
    } else if (beats(c[leader], c[i], rules)) {
      out.push_back(i);
    }
  }
  if (leader_drops) out.push_back(leader);
  std::sort(out.begin(), out.end());
  return out;
}

std::optional<std::size_t> replicates_to_decide(const Contender& a, const Contender& b,
                                                const ValidationRules& rules) {
  const MeanInterval d = paired_difference(a.objectives, b.objectives, rules.confidence);
  if (d.n < 2) return std::nullopt;
  // The interval's half-width shrinks as t s / sqrt(n).
  const double sd = d.std_error * std::sqrt(static_cast<double>(d.n));
  const double t = d.std_error > 0 ? (d.high - d.mean) / d.std_error : t_quantile(rules.confidence, d.n);
  std::optional<double> need;
  if (d.mean != 0) need = std::pow(t * sd / std::abs(d.mean), 2);
  if (rules.tolerance > 0) {
    const double band = rules.tolerance *
                        std::max(std::abs(mean_of(a.objectives, d.n)), std::abs(mean_of(b.objectives, d.n)));
    if (band > std::abs(d.mean)) {
      const double equal = std::pow(t * sd / (band - std::abs(d.mean)), 2);
      need = need ? std::min(*need, equal) : equal;
    }
  }
  if (!need) return std::nullopt;
  return static_cast<std::size_t>(std::min(std::ceil(*need), 1e9));
}

bool undecidable_within(const std::vector<Contender>& racing, const ValidationRules& rules,
                        std::size_t budget) {
  if (racing.size() < 2) return false;
  const std::size_t n = most_replicates(racing), leader = validation_leader(racing);
  if (n < kFutilityFrom) return false;
  for (std::size_t i = 0; i < racing.size(); ++i) {
    if (i == leader || racing[i].objectives.size() != n) continue;
    const std::optional<std::size_t> need = replicates_to_decide(racing[leader], racing[i], rules);
    if (need && *need <= 2 * budget) return false;
  }
  return true;
}

ValidationVerdict validation_verdict(const std::vector<Contender>& c, const ValidationRules& rules) {
  const double confidence = rules.confidence;
  ValidationVerdict v;
  v.replicates = most_replicates(c);
  v.leader = validation_leader(c);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].incumbent) v.incumbent = i;
  v.recommended = v.leader;
  if (rules.best_estimate) {
    v.preset_stands = v.incumbent && *v.incumbent == v.leader;
  } else if (v.incumbent && c[*v.incumbent].objectives.size() == v.replicates) {
    // The incumbent is still racing: only a contender that beats it on paired replicates replaces it.
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (i != *v.incumbent && c[i].objectives.size() == v.replicates &&
          beats(c[i], c[*v.incumbent], rules) && (!best || ranks_before(c[i], c[*best])))
        best = i;
    v.recommended = best.value_or(*v.incumbent);
    v.preset_stands = !best;
  }
  const Contender& r = c[v.recommended];
  v.best = mean_interval(r.objectives, confidence);
  if (v.incumbent && *v.incumbent != v.recommended)
    v.versus_incumbent = paired_difference(r.objectives, c[*v.incumbent].objectives, confidence);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (i != v.recommended && c[i].objectives.size() == v.replicates &&
        paired_difference(r.objectives, c[i].objectives, confidence).low <= 0)
      v.indistinguishable.push_back(i);
  for (std::size_t i : v.indistinguishable)
    if (!v.runner_up || ranks_before(c[i], c[*v.runner_up])) v.runner_up = i;
  if (v.runner_up) {
    v.versus_runner_up = paired_difference(r.objectives, c[*v.runner_up].objectives, confidence);
    v.replicates_to_decide =
        replicates_to_decide(r, c[*v.runner_up], ValidationRules{.confidence = confidence});
  }
  if (!r.holdout.empty()) {
    v.holdout_falls = claim_falls(r, c);
    v.holdout = holdout_claim(r, v.holdout_falls, confidence);
    if (v.incumbent && *v.incumbent != v.recommended && !c[*v.incumbent].holdout.empty())
      v.holdout_versus_incumbent = paired_difference(r.holdout, c[*v.incumbent].holdout, confidence);
  }
  return v;
}

std::vector<std::vector<Contender>> validation_contenders(const std::vector<RunRecord>& records,
                                                          std::size_t gaits) {
  struct Runs {
    std::map<std::uint64_t, std::pair<double, bool>> by_replicate, holdout;  // objective, ended by a fall
    std::size_t falls = 0, holdout_falls = 0;
  };
  std::vector<std::map<std::uint64_t, Runs>> per_gait(gaits);
  for (const RunRecord& r : records) {
    if (!is_validation_run(r) || r.gait_index >= gaits) continue;
    Runs& runs = per_gait[r.gait_index][r.candidate];
    if (r.replicate >= kHoldoutReplicates) {
      if (runs.holdout
              .emplace(r.replicate - kHoldoutReplicates,
                       std::pair{replicate_objective(r), replicate_ended_by_fall(r)})
              .second &&
          replicate_fell(r))
        ++runs.holdout_falls;
    } else if (runs.by_replicate
                   .emplace(r.replicate - kFreshReplicates,
                            std::pair{replicate_objective(r), replicate_ended_by_fall(r)})
                   .second &&
               replicate_fell(r)) {
      ++runs.falls;
    }
  }
  std::vector<std::vector<Contender>> out(gaits);
  for (std::size_t g = 0; g < gaits; ++g)
    for (const auto& [point, runs] : per_gait[g]) {
      Contender c;
      c.point = point;
      c.incumbent = point == incumbent_point(g);
      c.falls = runs.falls;
      // Replicates 0, 1, ... in order; a gap (a log cut by hand) ends the contender's series.
      for (const auto& [k, run] : runs.by_replicate) {
        if (k != c.objectives.size()) break;
        c.objectives.push_back(run.first);
        c.ended.push_back(run.second);
      }
      c.holdout_falls = runs.holdout_falls;
      for (const auto& [k, run] : runs.holdout) {
        if (k != c.holdout.size()) break;
        c.holdout.push_back(run.first);
        c.holdout_ended.push_back(run.second);
      }
      out[g].push_back(std::move(c));
    }
  return out;
}

}  // namespace gaitsweep::engine
