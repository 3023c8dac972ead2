#pragma once
// The seed's figures built from a run trace: CPG states (Fig. 10), footfall diagram (Fig. 11), desired vs
// actual foot position and joint angles of a leg (Fig. 7-9), yaw vs target (Fig. 26), roll and pitch (Fig.
// 27-28).

#include <filesystem>
#include <string>
#include <vector>

#include "reports/figure.hpp"
#include "reports/trace_csv.hpp"

namespace gaitsweep::reports {

/// Rows of the trace with t in [t_end - window, t_end]; window <= 0 keeps all.
struct Window {
  double seconds = 0.0;
};

[[nodiscard]] Figure cpg_states_figure(const Trace& t, Window w = {});
[[nodiscard]] Figure footfall_figure(const Trace& t, Window w = {1.0});
[[nodiscard]] Figure tracking_figure(const Trace& t, int leg = 0, Window w = {1.0});
[[nodiscard]] Figure yaw_figure(const Trace& t, double psi_target);
/// A gait schedule's lags of FL, RR and RL behind FR in their cycles (the trace's lag_ columns, footfall
/// timing) over time, one panel per leg, with the seed's gait matrices' values phi(0, j) (eq. 2-7) dashed:
/// the phases moving between the gait matrices.
[[nodiscard]] Figure phase_lag_figure(const Trace& t);
/// Roll and pitch over time and pitch against roll; `other` (may be null) is drawn dashed as the comparison.
[[nodiscard]] Figure attitude_figure(const Trace& t, const std::string& label, const Trace* other = nullptr,
                                     const std::string& other_label = "");

/// Renders every figure a single trace supports into dir: cpg_states (when the controller has a CPG),
/// footfall, tracking_L0, attitude, phase_lags with a gait schedule, and yaw when the trace ran heading
/// control. Returns the stems written.
std::vector<std::filesystem::path> plot_trace(const Trace& t, const std::filesystem::path& dir,
                                              double psi_target = 0.0, bool heading = false);

}  // namespace gaitsweep::reports
