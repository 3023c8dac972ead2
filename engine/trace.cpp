#include "engine/trace.hpp"

#include <charconv>
#include <vector>

#include "gaits/legs.hpp"

namespace gaitsweep::engine {
namespace {

constexpr const char* kJointNames[3] = {"hip", "thigh", "calf"};

std::vector<std::string> make_columns() {
  std::vector<std::string> c;
  for (const char* leg : gaits::kLegNames)
    for (const char* what : {"p_des", "p"})
      for (const char* axis : {"x", "y", "z"}) c.push_back(std::string(what) + "_" + leg + "_" + axis);
  for (const char* leg : gaits::kLegNames)
    for (const char* what : {"q_des", "q"})
      for (const char* j : kJointNames) c.push_back(std::string(what) + "_" + leg + "_" + j);
  for (const char* leg : gaits::kLegNames) c.push_back(std::string("contact_") + leg);
  for (const char* leg : gaits::kLegNames) c.push_back(std::string("force_") + leg);
  for (const char* b : {"base_x", "base_y", "base_z", "roll", "pitch", "yaw", "v_x", "v_y", "v_z", "omega_x",
                        "omega_y", "omega_z"})
    c.emplace_back(b);
  for (const char* leg : gaits::kLegNames)
    for (const char* j : kJointNames) c.push_back(std::string("tau_") + leg + "_" + j);
  c.emplace_back("vmc");
  // Foot-sphere centres in the world frame: what a replay checks its own kinematics against.
  for (const char* leg : gaits::kLegNames)
    for (const char* axis : {"x", "y", "z"}) c.push_back(std::string("foot_") + leg + "_w" + axis);
  return c;
}

}  // namespace

void append_csv_value(std::string& row, double v) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  row.push_back(',');
  row.append(buf, res.ptr);
}

const std::vector<std::string>& TraceWriter::common_columns() {
  static const std::vector<std::string> c = make_columns();
  return c;
}

TraceWriter::TraceWriter(std::ostream& out, int every) : out_(out), every_(every < 1 ? 1 : every) {
  line_.reserve(4096);
}

void TraceWriter::begin(const Controller& controller) {
  std::string header = "t";
  for (const std::string& c : controller.trace_columns()) header += "," + c;
  for (const std::string& c : common_columns()) header += "," + c;
  out_ << header << '\n';
}

void TraceWriter::record(long step, const Controller& c, const gaits::ControllerOutput& o,
                         const sim::SimState& s) {
  if (step % every_ != 0) return;
  line_.clear();
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, s.t);
  line_.append(buf, res.ptr);
  c.append_trace(line_);
  for (int leg = 0; leg < 4; ++leg) {
    for (int a = 0; a < 3; ++a) append_csv_value(line_, o.p_desired[leg][a]);
    for (int a = 0; a < 3; ++a) append_csv_value(line_, o.p_actual[leg][a]);
  }
  for (int leg = 0; leg < 4; ++leg) {
    for (int j = 0; j < 3; ++j) append_csv_value(line_, o.q_desired[3 * leg + j]);
    for (int j = 0; j < 3; ++j) append_csv_value(line_, s.q[3 * leg + j]);
  }
  for (int leg = 0; leg < 4; ++leg) append_csv_value(line_, s.feet[leg].contact ? 1 : 0);
  for (int leg = 0; leg < 4; ++leg) append_csv_value(line_, s.feet[leg].normal_force);
  for (int a = 0; a < 3; ++a) append_csv_value(line_, s.p_world_base[a]);
  for (int a = 0; a < 3; ++a) append_csv_value(line_, s.rpy[a]);
  for (int a = 0; a < 3; ++a) append_csv_value(line_, s.v_world[a]);
  for (int a = 0; a < 3; ++a) append_csv_value(line_, s.omega_world[a]);
  for (int i = 0; i < 12; ++i) append_csv_value(line_, s.tau[i]);
  append_csv_value(line_, o.vmc_applied ? 1 : 0);
  for (int leg = 0; leg < 4; ++leg)
    for (int a = 0; a < 3; ++a) append_csv_value(line_, s.feet[leg].p_world[a]);
  line_.push_back('\n');
  out_ << line_;
}

}  // namespace gaitsweep::engine
