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

ValidationVerdict validation_verdict(const std::vector<Contender>& c, double confidence) {
  ValidationVerdict v;
  v.replicates = most_replicates(c);
  v.leader = validation_leader(c);
  for (std::size_t i = 0; i < c.size(); ++i)
    if (c[i].incumbent) v.incumbent = i;
  v.recommended = v.leader;
  if (v.incumbent && c[*v.incumbent].objectives.size() == v.replicates) {
    // The incumbent is still racing: only a contender that beats it on paired replicates replaces it.
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < c.size(); ++i)
      if (i != *v.incumbent && c[i].objectives.size() == v.replicates &&
          paired_difference(c[i].objectives, c[*v.incumbent].objectives, confidence).low > 0 &&
          (!best || ranks_before(c[i], c[*best])))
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
  return v;
}

std::vector<std::vector<Contender>> validation_contenders(const std::vector<RunRecord>& records,
                                                          std::size_t gaits) {
  struct Runs {
    std::map<std::uint64_t, double> by_replicate;
    std::size_t falls = 0;
  };
  std::vector<std::map<std::uint64_t, Runs>> per_gait(gaits);
  for (const RunRecord& r : records) {
    if (!is_validation_run(r) || r.gait_index >= gaits) continue;
    Runs& runs = per_gait[r.gait_index][r.candidate];
    if (runs.by_replicate.emplace(r.replicate - kFreshReplicates, replicate_objective(r)).second &&
        replicate_fell(r))
      ++runs.falls;
  }
  std::vector<std::vector<Contender>> out(gaits);
  for (std::size_t g = 0; g < gaits; ++g)
    for (const auto& [point, runs] : per_gait[g]) {
      Contender c;
      c.point = point;
      c.incumbent = point == incumbent_point(g);
      c.falls = runs.falls;
      // Replicates 0, 1, ... in order; a gap (a log cut by hand) ends the contender's series.
      for (const auto& [k, objective] : runs.by_replicate) {
        if (k != c.objectives.size()) break;
        c.objectives.push_back(objective);
      }
      out[g].push_back(std::move(c));
    }
  return out;
}

}  // namespace gaitsweep::engine
