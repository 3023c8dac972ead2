#include "sim/mujoco/mujoco_world.hpp"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "sim/model_error.hpp"

namespace gaitsweep::sim {
namespace {

constexpr std::array<const char*, 4> kLegs = {"FR", "FL", "RR", "RL"};
constexpr std::array<const char*, 3> kJoints = {"_hip_joint", "_thigh_joint", "_calf_joint"};

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

void replace_once(std::string& text, const std::string& what, const std::string& with) {
  const std::size_t at = text.find(what);
  if (at == std::string::npos) throw ModelError("mujoco: the compiled model lacks '" + what + "'");
  text.replace(at, what.size(), with);
}

mjModel* load_from_memory(const std::string& name, const std::string& text) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), name.c_str(), static_cast<int>(text.size())) != 0)
    throw ModelError("mujoco: cannot create the in-memory file " + name);
  const int i = mj_findFileVFS(vfs.get(), name.c_str());
  std::memcpy(vfs->filedata[i], text.data(), text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name.c_str(), vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw ModelError(std::string("mujoco: ") + error);
  return m;
}

// URDF -> MJCF by MuJoCo's own compiler, then a free base, the floor, the options and the motors.
std::string mjcf_of(std::string_view urdf_xml, const WorldConfig& c) {
  std::string urdf(urdf_xml);
  replace_once(urdf, "<robot name=\"a1\">",
               "<robot name=\"a1\">\n  <mujoco><compiler discardvisual=\"true\" fusestatic=\"false\" "
               "balanceinertia=\"false\"/></mujoco>");
  std::unique_ptr<mjModel, ModelDeleter> urdf_model(load_from_memory("a1.urdf", urdf));
  const std::filesystem::path tmp =
      std::filesystem::temp_directory_path() / ("gaitsweep_mujoco_" + std::to_string(::getpid()) + ".xml");
  char error[1000] = "";
  if (!mj_saveLastXML(tmp.c_str(), urdf_model.get(), error, sizeof error))
    throw ModelError(std::string("mujoco: cannot save the compiled model: ") + error);
  std::ifstream in(tmp);
  std::stringstream s;
  s << in.rdbuf();
  in.close();
  std::filesystem::remove(tmp);
  std::string xml = s.str();
  std::ostringstream opt;
  opt << "<compiler angle=\"radian\" autolimits=\"true\"/>\n  <option timestep=\"" << c.dt
      << "\" gravity=\"0 0 " << c.gravity << "\"/>";
  replace_once(xml, "<compiler angle=\"radian\" autolimits=\"true\"/>", opt.str());
  std::ostringstream base;
  base << "<worldbody>\n    <geom name=\"floor\" type=\"plane\" size=\"100 100 0.1\" friction=\""
       << c.ground_friction << " 0.005 0.0001\"/>\n    <body name=\"base\" pos=\"" << c.init_position.x()
       << " " << c.init_position.y() << " " << c.init_position.z() << "\">\n      <freejoint name=\"root\"/>";
  replace_once(xml, "<worldbody>\n    <body name=\"base\" pos=\"0 0 0\">", base.str());
  std::ostringstream motors;
  motors << "  <actuator>\n";
  for (const char* leg : kLegs)
    for (const char* j : kJoints)
      motors << "    <motor name=\"" << leg << j << "_motor\" joint=\"" << leg << j << "\" ctrlrange=\""
             << -c.torque_limit << " " << c.torque_limit << "\"/>\n";
  motors << "  </actuator>\n</mujoco>";
  replace_once(xml, "</mujoco>", motors.str());
  return xml;
}

}  // namespace

struct MujocoWorld::Impl {
  WorldConfig config;
  std::unique_ptr<mjModel, ModelDeleter> model;
  std::unique_ptr<mjData, DataDeleter> data;
  std::array<int, 12> qpos{}, qvel{};
  std::array<int, 4> foot_geom{};
  int floor = -1;
  SimState state;

  Impl(std::string_view urdf, const WorldConfig& c) : config(c) {
    validate(c);
    model.reset(load_from_memory("a1.xml", mjcf_of(urdf, c)));
    data.reset(mj_makeData(model.get()));
    for (int leg = 0; leg < 4; ++leg) {
      for (int j = 0; j < 3; ++j) {
        const int id = mj_name2id(model.get(), mjOBJ_JOINT, (std::string(kLegs[leg]) + kJoints[j]).c_str());
        qpos[3 * leg + j] = model->jnt_qposadr[id];
        qvel[3 * leg + j] = model->jnt_dofadr[id];
        data->qpos[qpos[3 * leg + j]] = c.init_leg_q[j];
      }
      const int body = mj_name2id(model.get(), mjOBJ_BODY, (std::string(kLegs[leg]) + "_foot").c_str());
      foot_geom[leg] = model->body_geomadr[body];
    }
    floor = mj_name2id(model.get(), mjOBJ_GEOM, "floor");
    mj_forward(model.get(), data.get());
    read_state();
  }

  void read_state() {
    SimState& s = state;
    for (int i = 0; i < 12; ++i) {
      s.q[i] = data->qpos[qpos[i]];
      s.qd[i] = data->qvel[qvel[i]];
    }
    s.p_world_base = Eigen::Vector3d(data->qpos[0], data->qpos[1], data->qpos[2]);
    s.quat_world_base =
        Eigen::Quaterniond(data->qpos[3], data->qpos[4], data->qpos[5], data->qpos[6]).normalized();
    s.R_world_base = s.quat_world_base.toRotationMatrix();
    s.v_world = Eigen::Vector3d(data->qvel[0], data->qvel[1], data->qvel[2]);
    s.omega_base = Eigen::Vector3d(data->qvel[3], data->qvel[4], data->qvel[5]);  // MuJoCo: body frame
    s.omega_world = s.R_world_base * s.omega_base;
    s.v_base = s.R_world_base.transpose() * s.v_world;
    s.rpy = roll_pitch_yaw(s.quat_world_base);
    for (int f = 0; f < 4; ++f) {
      const mjtNum* p = data->geom_xpos + 3 * foot_geom[f];
      s.feet[f] = FootState{false, 0.0, Eigen::Vector3d(p[0], p[1], p[2])};
    }
    for (int i = 0; i < data->ncon; ++i) {
      const mjContact& c = data->contact[i];
      for (int f = 0; f < 4; ++f)
        if ((c.geom1 == floor && c.geom2 == foot_geom[f]) || (c.geom2 == floor && c.geom1 == foot_geom[f])) {
          s.feet[f].contact = true;
          mjtNum wrench[6];
          mj_contactForce(model.get(), data.get(), i, wrench);
          s.feet[f].normal_force += wrench[0];
        }
    }
  }

  std::optional<SimFailure> step(const JointVector& tau) {
    for (int i = 0; i < 12; ++i) {
      state.tau[i] =
          std::clamp(std::isfinite(tau[i]) ? tau[i] : 0.0, -config.torque_limit, config.torque_limit);
      data->ctrl[i] = state.tau[i];
    }
    mj_step(model.get(), data.get());
    state.t += config.dt;
    read_state();
    if (!state.q.allFinite() || !state.p_world_base.allFinite())
      return SimFailure{"mujoco: non-finite state at t = " + std::to_string(state.t) + " s"};
    return std::nullopt;
  }
};

MujocoWorld::MujocoWorld(std::string_view urdf_xml, const WorldConfig& config)
    : impl_(std::make_unique<Impl>(urdf_xml, config)) {}
MujocoWorld::~MujocoWorld() = default;

std::optional<SimFailure> MujocoWorld::settle(const Settling& settling) {
  for (int i = 0; i < settling.steps; ++i)
    if (auto f = impl_->step(settling_torque(settling, impl_->config, impl_->state))) return f;
  impl_->state.t = 0.0;
  return std::nullopt;
}

std::optional<SimFailure> MujocoWorld::step(const JointVector& tau) {
  return impl_->step(tau);
}
const SimState& MujocoWorld::state() const {
  return impl_->state;
}
const char* MujocoWorld::version() {
  return mj_versionString();
}

}  // namespace gaitsweep::sim
