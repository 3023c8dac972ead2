#include "reports/trace_plots.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "gaits/gait.hpp"
#include "gaits/legs.hpp"

namespace gaitsweep::reports {
namespace {

struct Rows {
  std::size_t first = 0, last = 0;
};

Rows rows_of(const Trace& t, Window w) {
  const std::vector<double>& time = t.column("t");
  Rows r{0, time.size()};
  if (w.seconds > 0 && !time.empty())
    while (r.first < time.size() && time[r.first] < time.back() - w.seconds) ++r.first;
  return r;
}

std::vector<double> slice(const std::vector<double>& v, Rows r) {
  return std::vector<double>(v.begin() + static_cast<long>(r.first), v.begin() + static_cast<long>(r.last));
}

Series series(const Trace& t, const std::string& col, Rows r, const std::string& label, Color c,
              bool dashed = false) {
  return Series{label, slice(t.column("t"), r), slice(t.column(col), r), c, dashed, false};
}

}  // namespace

Figure cpg_states_figure(const Trace& t, Window w) {
  const Rows r = rows_of(t, w);
  Figure f;
  f.rows = 4;
  f.cols = 2;
  f.height = 1100;
  for (int leg = 0; leg < 4; ++leg) {
    const std::string n = gaits::kLegNames[leg];
    Panel a{n + ": amplitude r and phase theta", "t [s]", "r [-], theta [rad]", {}, {}, {}, {}, {}};
    a.series.push_back(series(t, "r_" + n, r, "r", Color::blue));
    a.series.push_back(series(t, "theta_" + n, r, "theta", Color::orange));
    Panel b{n + ": rates", "t [s]", "r_dot [1/s], theta_dot [rad/s]", {}, {}, {}, {}, {}};
    b.series.push_back(series(t, "r_dot_" + n, r, "r_dot", Color::green));
    b.series.push_back(series(t, "theta_dot_" + n, r, "theta_dot", Color::red));
    f.panels.push_back(a);
    f.panels.push_back(b);
  }
  return f;
}

Figure phase_lag_figure(const Trace& t) {
  // Lags shown in [-π/4, 7π/4), so that the seed's values 0, π/2, π and 3π/2 do not sit on the wrap.
  auto shown = [](double lag) { return gaits::wrap_2pi(lag + std::numbers::pi / 4) - std::numbers::pi / 4; };
  const std::vector<double>& time = t.column("t");
  Figure f;
  f.rows = 3;
  f.height = 1000;
  f.title = "Phase lags behind FR under the schedule (dashed: the seed's gait matrices)";
  const Color colors[] = {Color::green, Color::red, Color::purple, Color::orange};
  for (int leg = 1; leg < gaits::kNumLegs; ++leg) {
    const std::string n = gaits::kLegNames[leg];
    Panel p{n + " behind FR in its cycle", "t [s]", "lag [rad]", {}, {}, {}, {}, {}};
    p.y_range = std::make_pair(-std::numbers::pi / 4, 7 * std::numbers::pi / 4);
    Series lag{"CPG", time, {}, Color::blue, false, false};
    for (double v : t.column("lag_" + n)) lag.y.push_back(shown(v));
    p.series.push_back(std::move(lag));
    // One dashed line per distinct value of phi(0, leg), labelled with the gaits that have it.
    std::vector<std::pair<double, std::string>> levels;
    for (gaits::Gait g : gaits::kSeedGaits) {
      const double v = shown(gaits::phase_offsets(g)(0, leg));
      const std::string name(enum_names(g)[static_cast<std::size_t>(g)]);
      auto it = std::find_if(levels.begin(), levels.end(),
                             [&](const auto& l) { return std::abs(l.first - v) < 1e-9; });
      if (it == levels.end())
        levels.emplace_back(v, name);
      else
        it->second += ", " + name;
    }
    for (std::size_t k = 0; k < levels.size(); ++k)
      p.series.push_back(Series{levels[k].second,
                                {time.front(), time.back()},
                                {levels[k].first, levels[k].first},
                                colors[k % 4],
                                true,
                                false});
    f.panels.push_back(std::move(p));
  }
  return f;
}

Figure footfall_figure(const Trace& t, Window w) {
  const Rows r = rows_of(t, w);
  const std::vector<double>& time = t.column("t");
  Figure f;
  f.height = 420;
  Panel p{"Foot contacts (bars: stance)", "t [s]", "", {}, {}, {}, {}, {}};
  // Bottom to top: RL, RR, FL, FR, so FR reads first as in the seed's Figure 11.
  for (int leg = 3; leg >= 0; --leg)
    p.row_names.push_back(std::string(gaits::kLegNames[leg]) + " (L" + std::to_string(leg) + ")");
  const Color colors[4] = {Color::blue, Color::orange, Color::green, Color::red};
  for (int leg = 0; leg < 4; ++leg) {
    const std::vector<double>& c = t.column(std::string("contact_") + gaits::kLegNames[leg]);
    Bars b{gaits::kLegNames[leg], 3 - leg, {}, colors[leg]};
    const double dt = time.size() > 1 ? time[1] - time[0] : 0.001;
    for (std::size_t i = r.first; i < r.last; ++i) {
      if (c[i] < 0.5) continue;
      const std::size_t start = i;
      while (i + 1 < r.last && c[i + 1] >= 0.5) ++i;
      b.spans.emplace_back(time[start], time[i] + dt);
    }
    p.bars.push_back(b);
  }
  f.panels.push_back(p);
  return f;
}

Figure tracking_figure(const Trace& t, int leg, Window w) {
  const Rows r = rows_of(t, w);
  const std::string n = gaits::kLegNames[leg];
  Figure f;
  f.rows = 2;
  f.cols = 3;
  const char* axes[3] = {"x", "y", "z"};
  const char* joints[3] = {"hip", "thigh", "calf"};
  for (int a = 0; a < 3; ++a) {
    Panel p{
        n + " foot " + axes[a] + " (leg frame)", "t [s]", std::string(axes[a]) + " [m]", {}, {}, {}, {}, {}};
    p.series.push_back(series(t, "p_des_" + n + "_" + axes[a], r, "desired", Color::blue));
    p.series.push_back(series(t, "p_" + n + "_" + axes[a], r, "actual", Color::orange));
    f.panels.push_back(p);
  }
  for (int j = 0; j < 3; ++j) {
    Panel p{n + " " + joints[j] + " angle q" + std::to_string(j), "t [s]", "q [rad]", {}, {}, {}, {}, {}};
    p.series.push_back(series(t, "q_des_" + n + "_" + joints[j], r, "desired", Color::blue));
    p.series.push_back(series(t, "q_" + n + "_" + joints[j], r, "actual", Color::orange));
    f.panels.push_back(p);
  }
  return f;
}

Figure yaw_figure(const Trace& t, double psi_target) {
  const Rows r = rows_of(t, {});
  Figure f;
  f.rows = 2;
  f.height = 700;
  Panel flag{"Heading VMC applied (1) or not (0)", "t [s]", "VMC [-]", {}, {}, {}, {}, {}};
  flag.series.push_back(series(t, "vmc", r, "", Color::blue));
  flag.y_range = std::pair{-0.1, 1.1};
  Panel yaw{"Yaw of the base", "t [s]", "psi [rad]", {}, {}, {}, {}, {}};
  Series target{"target", slice(t.column("t"), r), {}, Color::blue, true, false};
  target.y.assign(target.x.size(), psi_target);
  yaw.series.push_back(target);
  yaw.series.push_back(series(t, "yaw", r, "actual", Color::orange));
  f.panels = {flag, yaw};
  return f;
}

Figure attitude_figure(const Trace& t, const std::string& label, const Trace* other,
                       const std::string& other_label) {
  Figure f;
  f.rows = 1;
  f.cols = 3;
  f.width = 1500;
  f.height = 480;
  Panel roll{"Roll", "t [s]", "roll [rad]", {}, {}, {}, {}, {}};
  Panel pitch{"Pitch", "t [s]", "pitch [rad]", {}, {}, {}, {}, {}};
  Panel phase{"Pitch against roll", "roll [rad]", "pitch [rad]", {}, {}, {}, {}, {}};
  auto add = [&](const Trace& tr, const std::string& lab, Color c) {
    const Rows r = rows_of(tr, {});
    roll.series.push_back(series(tr, "roll", r, lab, c));
    pitch.series.push_back(series(tr, "pitch", r, lab, c));
    phase.series.push_back(
        Series{lab, slice(tr.column("roll"), r), slice(tr.column("pitch"), r), c, false, false});
  };
  add(t, label, Color::blue);
  if (other) add(*other, other_label, Color::orange);
  f.panels = {roll, pitch, phase};
  return f;
}

std::vector<std::filesystem::path> plot_trace(const Trace& t, const std::filesystem::path& dir,
                                              double psi_target, bool heading) {
  std::vector<std::filesystem::path> out;
  auto emit = [&](const Figure& f, const std::string& name) {
    render(f, dir / name);
    out.push_back(dir / name);
  };
  if (t.has("r_FR")) emit(cpg_states_figure(t), "cpg_states");  // a policy's trace has no CPG
  emit(footfall_figure(t), "footfall");
  emit(tracking_figure(t, 0), "tracking_L0");
  emit(attitude_figure(t, "run"), "attitude");
  if (t.has("lag_FL") && t.rows() > 0) emit(phase_lag_figure(t), "phase_lags");
  if (heading) emit(yaw_figure(t, psi_target), "yaw");
  return out;
}

}  // namespace gaitsweep::reports
