#include "sim/mujoco/mujoco_world.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "sim/model_error.hpp"

namespace gaitsweep::sim {
namespace {

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

mjModel* compile(const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* name = "a1.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(xml.size())) != 0)
    throw ModelError("mujoco: cannot create the in-memory model file");
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], xml.data(), xml.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (!m) throw ModelError(std::string("mujoco: the model does not compile: ") + error);
  return m;
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream o;
  o.precision(17);
  o << v.x() << ' ' << v.y() << ' ' << v.z();
  return o.str();
}

std::string quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  std::ostringstream o;
  o.precision(17);
  o << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z();
  return o.str();
}

std::string frame(const Eigen::Isometry3d& X) {
  return "pos=\"" + vec(X.translation()) + "\" quat=\"" + quat(X.linear()) + "\"";
}

Eigen::Matrix3d rpy_matrix(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::string geom_name(int link, std::size_t shape) {
  std::ostringstream o;  // (a stream: GCC 12 warns falsely on "l" + std::to_string(...))
  o << 'l' << link << 's' << shape;
  return o.str();
}

// MJCF of the (merged) model: one body per link, its inertia about the COM in the link axes, a hinge per
// revolute joint, the collision primitives as geoms. MuJoCo takes the larger friction of two geoms, so every
// geom gets robot_friction * ground_friction: the product rule of the Bullet world.
std::string mjcf_of(const A1Model& m, const WorldConfig& c) {
  const double mu = c.robot_friction * c.ground_friction;
  std::ostringstream x;
  x.precision(17);
  x << "<mujoco model=\"a1\">\n  <compiler angle=\"radian\" autolimits=\"true\" inertiafromgeom=\"false\"/>\n"
    << "  <option timestep=\"" << c.dt << "\" gravity=\"0 0 " << c.gravity << "\" iterations=\""
    << c.solver.iterations << "\"/>\n"
    << "  <default><geom friction=\"" << mu << " 0.005 0.0001\"/></default>\n  <worldbody>\n"
    << "    <geom name=\"ground\" type=\"box\" pos=\"80 0 -5\" size=\"100 100 5\"/>\n";
  for (std::size_t b = 0; b < c.terrain.boxes.size(); ++b) {
    const TerrainBox& t = c.terrain.boxes[b];
    x << "    <geom name=\"terrain" << b << "\" type=\"box\" pos=\"" << vec(t.center) << "\" quat=\""
      << quat(rpy_matrix(t.rpy)) << "\" size=\"" << vec(t.half_extents) << "\"/>\n";
  }
  std::vector<std::vector<int>> children(m.links.size());
  for (std::size_t k = 1; k < m.links.size(); ++k) children[m.links[k].parent].push_back(static_cast<int>(k));
  const std::function<void(int, const std::string&)> body = [&](int k, const std::string& indent) {
    const ModelLink& l = m.links[k];
    if (k == 0) {
      x << indent << "<body name=\"" << l.name << "\" pos=\"" << vec(c.init_position) << "\">\n"
        << indent << "  <freejoint name=\"root\"/>\n";
    } else {
      x << indent << "<body name=\"" << l.name << "\" " << frame(l.X_parent_joint) << ">\n";
      if (l.joint_type != JointType::revolute)
        throw ModelError("mujoco: link '" + l.name + "' hangs on a fixed joint after merging");
      x << indent << "  <joint name=\"" << l.joint_name << "\" type=\"hinge\" axis=\"" << vec(l.axis) << "\"";
      if (l.lower <= l.upper) x << " range=\"" << l.lower << ' ' << l.upper << "\"";
      x << " damping=\"0\" armature=\"0\" frictionloss=\"0\"/>\n";
    }
    const Eigen::Matrix3d& I = l.I_com;
    x << indent << "  <inertial pos=\"" << vec(l.p_link_com) << "\" mass=\"" << l.mass << "\" fullinertia=\""
      << I(0, 0) << ' ' << I(1, 1) << ' ' << I(2, 2) << ' ' << I(0, 1) << ' ' << I(0, 2) << ' ' << I(1, 2)
      << "\"/>\n";
    for (std::size_t s = 0; s < l.shapes.size(); ++s) {
      const CollisionShape& sh = l.shapes[s];
      x << indent << "  <geom name=\"" << geom_name(k, s) << "\" " << frame(sh.X_link_shape);
      switch (sh.kind) {
        case CollisionShape::Kind::box:
          x << " type=\"box\" size=\"" << vec(sh.size / 2) << "\"";
          break;
        case CollisionShape::Kind::sphere:
          x << " type=\"sphere\" size=\"" << sh.size.x() << "\"";
          break;
        case CollisionShape::Kind::cylinder:
          x << " type=\"cylinder\" size=\"" << sh.size.x() << ' ' << sh.size.y() / 2 << "\"";
          break;
      }
      x << "/>\n";
    }
    for (int child : children[k]) body(child, indent + "  ");
    x << indent << "</body>\n";
  };
  body(0, "    ");
  x << "  </worldbody>\n  <actuator>\n";
  for (int motor : m.motor_links)
    x << "    <motor joint=\"" << m.links[motor].joint_name << "\" ctrlrange=\"" << -c.torque_limit << ' '
      << c.torque_limit << "\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

struct MujocoSnapshot final : WorldSnapshot {
  SimState state;
  double time = 0;
  std::vector<mjtNum> qpos, qvel, qacc_warmstart, act, ctrl;
};

template <class T>
void copy_out(std::vector<T>& to, const T* from, int n) {
  to.assign(from, from + n);
}

}  // namespace

struct MujocoWorld::Impl {
  WorldConfig config;
  A1Model model;
  std::string xml;
  std::unique_ptr<mjModel, ModelDeleter> mj;
  std::unique_ptr<mjData, DataDeleter> data;
  std::array<int, 12> qpos{}, qvel{};
  std::array<int, 4> foot_geom{};
  int trunk_body = -1;
  SimState state;
  std::unique_ptr<MujocoSnapshot> initial;

  Impl(const A1Model& m, const WorldConfig& c) : config(c) {
    validate(c);
    if (c.count_solver_iterations)
      throw ModelError("mujoco: count_solver_iterations is a Bullet setting; the MuJoCo world cannot count");
    model = merge_fixed_links(with_payload(m, c.payload));
    xml = mjcf_of(model, c);
    mj.reset(compile(xml));
    data.reset(mj_makeData(mj.get()));
    for (int i = 0; i < 12; ++i) {
      const std::string& name = model.links[model.motor_links[i]].joint_name;
      const int id = mj_name2id(mj.get(), mjOBJ_JOINT, name.c_str());
      if (id < 0) throw ModelError("mujoco: joint '" + name + "' is missing from the compiled model");
      qpos[i] = mj->jnt_qposadr[id];
      qvel[i] = mj->jnt_dofadr[id];
      data->qpos[qpos[i]] = c.init_leg_q[i % 3];
    }
    for (int f = 0; f < 4; ++f)
      foot_geom[f] =
          mj_name2id(mj.get(), mjOBJ_GEOM,
                     geom_name(model.foot_links[f], static_cast<std::size_t>(model.foot_shapes[f])).c_str());
    trunk_body = mj_name2id(mj.get(), mjOBJ_BODY, model.links[0].name.c_str());
    if (trunk_body < 0) throw ModelError("mujoco: the trunk body is missing from the compiled model");
    mj_forward(mj.get(), data.get());
    read_state();
    initial = take_snapshot();
  }

  void set_base_force(const Eigen::Vector3d& f) {
    for (int k = 0; k < 3; ++k) data->xfrc_applied[6 * trunk_body + k] = f[k];  // at the body's COM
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
      s.feet[f] = FootState{false, 0.0, Eigen::Vector3d::Zero(), Eigen::Vector3d(p[0], p[1], p[2])};
    }
    for (int i = 0; i < data->ncon; ++i) {
      const mjContact& con = data->contact[i];
      for (int f = 0; f < 4; ++f) {
        const int other =
            con.geom1 == foot_geom[f] ? con.geom2 : (con.geom2 == foot_geom[f] ? con.geom1 : -1);
        if (other < 0 || mj->geom_bodyid[other] != 0) continue;  // only the ground and terrain (world body)
        s.feet[f].contact = true;
        mjtNum wrench[6];
        mj_contactForce(mj.get(), data.get(), i, wrench);
        s.feet[f].normal_force += wrench[0];
        // Contact frame rows: normal (geom1 -> geom2), two tangents; the force acts on geom2 along them.
        const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> frame(con.frame);
        const Eigen::Vector3d on_geom2 = frame.transpose() * Eigen::Vector3d(wrench[0], wrench[1], wrench[2]);
        s.feet[f].force_world += con.geom2 == foot_geom[f] ? on_geom2 : Eigen::Vector3d(-on_geom2);
      }
    }
  }

  // tau finite and clipped (PhysicsWorld::step).
  void advance(const JointVector& tau) {
    for (int i = 0; i < 12; ++i) {
      state.tau[i] = tau[i];
      data->ctrl[i] = tau[i];
    }
    mj_step(mj.get(), data.get());
    state.t += config.dt;
    read_state();
  }

  std::unique_ptr<MujocoSnapshot> take_snapshot() const {
    auto s = std::make_unique<MujocoSnapshot>();
    s->state = state;
    s->time = data->time;
    copy_out(s->qpos, data->qpos, mj->nq);
    copy_out(s->qvel, data->qvel, mj->nv);
    copy_out(s->qacc_warmstart, data->qacc_warmstart, mj->nv);
    copy_out(s->act, data->act, mj->na);
    copy_out(s->ctrl, data->ctrl, mj->nu);
    return s;
  }

  void restore(const MujocoSnapshot& s) {
    if (s.qpos.size() != static_cast<std::size_t>(mj->nq) ||
        s.qvel.size() != static_cast<std::size_t>(mj->nv))
      throw ModelError("restore: the snapshot is of a MuJoCo world with another model");
    mj_resetData(mj.get(), data.get());
    data->time = s.time;
    std::copy(s.qpos.begin(), s.qpos.end(), data->qpos);
    std::copy(s.qvel.begin(), s.qvel.end(), data->qvel);
    std::copy(s.qacc_warmstart.begin(), s.qacc_warmstart.end(), data->qacc_warmstart);
    std::copy(s.act.begin(), s.act.end(), data->act);
    std::copy(s.ctrl.begin(), s.ctrl.end(), data->ctrl);
    set_base_force(Eigen::Vector3d::Zero());
    mj_forward(mj.get(), data.get());
    state = s.state;
  }
};

MujocoWorld::MujocoWorld(const A1Model& model, const WorldConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
MujocoWorld::~MujocoWorld() = default;

void MujocoWorld::advance(const JointVector& tau) {
  impl_->advance(tau);
}
void MujocoWorld::set_base_force(const Eigen::Vector3d& force_world) {
  impl_->set_base_force(force_world);
}
const SimState& MujocoWorld::state() const {
  return impl_->state;
}
const WorldConfig& MujocoWorld::config() const {
  return impl_->config;
}
double MujocoWorld::robot_mass() const {
  return impl_->model.total_mass();
}
const std::string& MujocoWorld::mjcf() const {
  return impl_->xml;
}
void MujocoWorld::set_time(double t) {
  impl_->state.t = t;
}

std::unique_ptr<WorldSnapshot> MujocoWorld::snapshot() const {
  return impl_->take_snapshot();
}
void MujocoWorld::restore(const WorldSnapshot& snapshot) {
  const auto* s = dynamic_cast<const MujocoSnapshot*>(&snapshot);
  if (!s) throw ModelError("restore: the snapshot is not of a MuJoCo world");
  impl_->restore(*s);
}
void MujocoWorld::reset() {
  impl_->restore(*impl_->initial);
}

PhysicsInfo MujocoWorld::info() const {
  const mjOption& o = impl_->mj->opt;
  const WorldConfig& c = impl_->config;
  PhysicsInfo i;
  i.backend = "mujoco";
  i.engine = "MuJoCo, Newton solver, pyramidal friction cones";
  i.version = mj_versionString();
  i.settings = {{"dt", o.timestep},
                {"gravity", o.gravity[2]},
                {"solver_iterations", o.iterations},
                {"tolerance", o.tolerance},
                {"robot_friction", c.robot_friction},
                {"ground_friction", c.ground_friction},
                {"torque_limit", c.torque_limit}};
  return i;
}

}  // namespace gaitsweep::sim
