#include "sim/a1_model.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <memory>
#include <sstream>

#include <btBulletCollisionCommon.h>
#include <urdf_parser/urdf_parser.h>

#include "sim/bullet_shapes.hpp"
#include "sim/model_error.hpp"
#include "sim/self_collision.hpp"
#include "sim/urdf_checks.hpp"

namespace gaitsweep::sim {
namespace {

using detail::check_urdf_values;

constexpr std::array<const char*, 4> kLegNames = {"FR", "FL", "RR", "RL"};
constexpr std::array<const char*, 3> kJointSuffix = {"_hip_joint", "_thigh_joint", "_calf_joint"};

Eigen::Isometry3d to_isometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .toRotationMatrix();
  return X;
}

// A shape's frame in the link's inertial (COM) frame, as URDF2Bullet places it in the compound: the COM
// offset only (the inertial rpy is not used without URDF_USE_INERTIA_FROM_FILE).
Eigen::Isometry3d shape_in_com_frame(const ModelLink& link, const CollisionShape& s) {
  Eigen::Isometry3d X_com_link = Eigen::Isometry3d::Identity();
  X_com_link.translation() = -link.p_link_com;
  return X_com_link * s.X_link_shape;
}

// Diagonal inertia of a solid box the size of the collision compound's AABB in the COM frame, as PyBullet
// computes it when URDF_USE_INERTIA_FROM_FILE is not given (btCompoundShape::calculateLocalInertia).
Eigen::Matrix3d aabb_box_inertia(const ModelLink& link) {
  btCompoundShape compound;
  compound.setMargin(detail::kUrdfMargin);
  std::vector<std::unique_ptr<btCollisionShape>> children;
  for (const CollisionShape& s : link.shapes) {
    std::unique_ptr<btCollisionShape> child = detail::make_bullet_shape(s);
    compound.addChildShape(detail::to_bullet(shape_in_com_frame(link, s)), child.get());
    children.push_back(std::move(child));
  }
  Eigen::Vector3d L;
  if (link.shapes.empty()) {
    L.setConstant(2 * detail::kUrdfMargin);  // an empty compound's AABB is its margin on every side
  } else {
    btVector3 lo, hi;
    compound.getAabb(btTransform::getIdentity(), lo, hi);
    L = Eigen::Vector3d(hi.x() - lo.x(), hi.y() - lo.y(), hi.z() - lo.z());
  }
  const double m = link.mass;
  return Eigen::Vector3d(m / 12 * (L.y() * L.y() + L.z() * L.z()), m / 12 * (L.x() * L.x() + L.z() * L.z()),
                         m / 12 * (L.x() * L.x() + L.y() * L.y()))
      .asDiagonal();
}

// PyBullet's rule (URDF2Bullet, without URDF_USE_INERTIA_FROM_FILE): a compound of exactly one child at
// exactly the identity transform is replaced by that child, whose own calculateLocalInertia gives the
// inertia (a solid sphere's 2/5 m r^2 for the A1's feet, the box's for imu_link); every other link gets the
// compound's AABB box.
Eigen::Matrix3d pybullet_inertia(const ModelLink& link) {
  if (link.shapes.size() == 1 &&
      shape_in_com_frame(link, link.shapes[0]).matrix() == Eigen::Matrix4d::Identity()) {
    const std::unique_ptr<btCollisionShape> child = detail::make_bullet_shape(link.shapes[0]);
    btVector3 I;
    child->calculateLocalInertia(link.mass, I);
    return Eigen::Vector3d(I.x(), I.y(), I.z()).asDiagonal();
  }
  return aabb_box_inertia(link);
}

CollisionShape to_shape(const urdf::Collision& c, const std::string& link_name) {
  CollisionShape s;
  s.X_link_shape = to_isometry(c.origin);
  if (!c.geometry) throw ModelError("model: link '" + link_name + "' has a collision without geometry");
  switch (c.geometry->type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(*c.geometry);
      s.kind = CollisionShape::Kind::box;
      s.size = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::SPHERE:
      s.kind = CollisionShape::Kind::sphere;
      s.size = Eigen::Vector3d(static_cast<const urdf::Sphere&>(*c.geometry).radius, 0, 0);
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cy = static_cast<const urdf::Cylinder&>(*c.geometry);
      s.kind = CollisionShape::Kind::cylinder;
      s.size = Eigen::Vector3d(cy.radius, cy.length, 0);
      break;
    }
    default:
      throw ModelError("model: link '" + link_name +
                       "' uses a mesh collision; only box, sphere and cylinder primitives are supported");
  }
  if ((s.size.array() < 0).any() || !s.size.allFinite())
    throw ModelError("model: link '" + link_name +
                     "' has a collision shape with a negative or non-finite size");
  return s;
}

}  // namespace

double A1Model::total_mass() const {
  double m = 0;
  for (const ModelLink& l : links) m += l.mass;
  return m;
}

int A1Model::link_index(std::string_view name) const {
  for (std::size_t i = 0; i < links.size(); ++i)
    if (links[i].name == name) return static_cast<int>(i);
  return -1;
}

namespace {

// A link's joint from its URDF parent joint: revolute (axis, limits, effort) or fixed.
void read_joint(const urdf::Link& link, ModelLink& out) {
  if (const urdf::JointConstSharedPtr j = link.parent_joint) {
    out.joint_name = j->name;
    out.X_parent_joint = to_isometry(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::REVOLUTE) {
      out.joint_type = JointType::revolute;
      Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
      if (axis.norm() < 1e-12) throw ModelError("model: joint '" + j->name + "' has a zero axis");
      out.axis = axis.normalized();
      if (!j->limits) throw ModelError("model: revolute joint '" + j->name + "' has no <limit>");
      out.lower = j->limits->lower;
      out.upper = j->limits->upper;
      out.effort = j->limits->effort;
    } else if (j->type == urdf::Joint::FIXED) {
      out.joint_type = JointType::fixed;
    } else {
      std::string accepted;
      for (std::string_view t : enum_names(JointType{}))
        accepted.append(accepted.empty() ? "" : ", ").append(t);
      throw ModelError("model: joint '" + j->name + "' has an unsupported type; accepted: " + accepted);
    }
  }
}

// A link's mass, centre of mass and inertia about it (link axes); every link needs them.
void read_inertial(const urdf::Link& link, ModelLink& out) {
  if (link.inertial) {
    out.mass = link.inertial->mass;
    if (!(out.mass > 0) || !std::isfinite(out.mass))
      throw ModelError("model: link '" + link.name + "' has mass " + std::to_string(out.mass) +
                       "; expected a positive finite mass [kg]");
    const Eigen::Isometry3d X_link_inertial = to_isometry(link.inertial->origin);
    out.p_link_com = X_link_inertial.translation();
    const auto& in = *link.inertial;
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    out.I_com = X_link_inertial.linear() * I * X_link_inertial.linear().transpose();
  } else {
    throw ModelError("model: link '" + link.name + "' has no <inertial>; every link needs a mass");
  }
}

// The motors, feet and foot spheres of the four legs, FR, FL, RR, RL.
void find_legs(A1Model& model) {
  for (int leg = 0; leg < 4; ++leg) {
    for (int j = 0; j < 3; ++j) {
      const std::string joint = std::string(kLegNames[leg]) + kJointSuffix[j];
      int found = -1;
      for (std::size_t i = 0; i < model.links.size(); ++i)
        if (model.links[i].joint_name == joint) found = static_cast<int>(i);
      if (found < 0)
        throw ModelError("model: no joint named '" + joint + "'; the A1 needs FR/FL/RR/RL hip, thigh, calf");
      if (model.links[found].joint_type != JointType::revolute)
        throw ModelError("model: joint '" + joint + "' must be revolute");
      model.motor_links[leg * 3 + j] = found;
    }
    const std::string foot = std::string(kLegNames[leg]) + "_foot";
    model.foot_links[leg] = model.link_index(foot);
    if (model.foot_links[leg] < 0) throw ModelError("model: no link named '" + foot + "'");
    const ModelLink& f = model.links[model.foot_links[leg]];
    if (f.shapes.size() != 1 || f.shapes[0].kind != CollisionShape::Kind::sphere)
      throw ModelError("model: link '" + foot + "' must have exactly one sphere collision");
    model.foot_shapes[leg] = 0;
  }
}

}  // namespace

A1Model parse_a1_model(std::string_view urdf_xml, InertiaMode mode) {
  check_urdf_values(urdf_xml);  // clear messages for what urdfdom would misreport or let through
  const std::string xml(urdf_xml);
  urdf::ModelInterfaceSharedPtr urdf_model = urdf::parseURDF(xml);
  if (!urdf_model)
    throw ModelError("model: the URDF text could not be parsed (malformed XML or URDF structure)");
  urdf::LinkConstSharedPtr root = urdf_model->getRoot();
  if (!root) throw ModelError("model: the URDF has no root link");

  // urdfdom keeps joints in a std::map, so children come out sorted by name. PyBullet numbers links
  // depth-first in file order; restore that order from each joint's position in the text.
  auto file_position = [&xml](const std::string& joint_name) {
    const std::size_t at = xml.find("name=\"" + joint_name + "\"");
    return at == std::string::npos ? xml.size() : at;
  };

  A1Model model;
  model.inertia_mode = mode;
  std::function<void(const urdf::Link&, int)> visit = [&](const urdf::Link& link, int parent) {
    ModelLink out;
    out.name = link.name;
    out.parent = parent;
    read_joint(link, out);
    read_inertial(link, out);
    for (const urdf::CollisionSharedPtr& c : link.collision_array) {
      out.shapes.push_back(to_shape(*c, link.name));
      out.shapes.back().source_link = link.name;
    }

    const int self = static_cast<int>(model.links.size());
    model.links.push_back(std::move(out));
    std::vector<urdf::LinkSharedPtr> children = link.child_links;
    std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
      return file_position(a->parent_joint->name) < file_position(b->parent_joint->name);
    });
    for (const auto& c : children) visit(*c, self);
  };
  visit(*root, -1);

  if (mode == InertiaMode::pybullet)
    for (ModelLink& l : model.links) l.I_com = pybullet_inertia(l);
  if (mode == InertiaMode::aabb)
    for (ModelLink& l : model.links) l.I_com = aabb_box_inertia(l);
  for (const ModelLink& l : model.links)
    if ((l.I_com.diagonal().array() < 0).any())
      throw ModelError("model: link '" + l.name + "' has a negative principal inertia");

  find_legs(model);
  model.trunk_link = model.link_index("trunk");
  if (model.trunk_link < 0) throw ModelError("model: no link named 'trunk'");
  return model;
}

A1Model with_payload(const A1Model& model, const Payload& payload) {
  if (!(payload.mass >= 0) || !std::isfinite(payload.mass))
    throw ModelError("payload: mass = " + std::to_string(payload.mass) +
                     " is invalid; expected 0 <= mass [kg]");
  if (!payload.p_trunk.allFinite()) throw ModelError("payload: offset must be finite");
  A1Model out = model;
  if (payload.mass == 0) return out;
  ModelLink& trunk = out.links[out.trunk_link];
  const double m = trunk.mass + payload.mass;
  const Eigen::Vector3d c = (trunk.mass * trunk.p_link_com + payload.mass * payload.p_trunk) / m;
  // Parallel-axis theorem for both bodies about the combined COM: I += m (|d|^2 E - d d^T).
  auto shift = [](double mass, const Eigen::Vector3d& d) {
    return mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  trunk.I_com =
      trunk.I_com + shift(trunk.mass, trunk.p_link_com - c) + shift(payload.mass, payload.p_trunk - c);
  trunk.mass = m;
  trunk.p_link_com = c;
  return out;
}

}  // namespace gaitsweep::sim

namespace gaitsweep::sim {

A1Model merge_fixed_links(const A1Model& model) {
  struct Member {
    double mass;
    Eigen::Vector3d com;  // in the merged link's frame
    Eigen::Matrix3d I;    // about the member's COM, merged link's axes
  };
  A1Model out;
  out.inertia_mode = model.inertia_mode;
  out.self_collision = model.self_collision;  // it holds the merged layout's analysis too
  std::vector<int> new_index(model.links.size());
  std::vector<Eigen::Isometry3d> X_new_old(model.links.size());
  std::vector<std::vector<Member>> members;
  for (std::size_t k = 0; k < model.links.size(); ++k) {
    const ModelLink& l = model.links[k];
    const bool keeps_joint = l.parent < 0 || l.joint_type == JointType::revolute;
    if (keeps_joint) {
      ModelLink n = l;
      n.shapes.clear();
      if (l.parent >= 0) {
        n.parent = new_index[l.parent];
        n.X_parent_joint = X_new_old[l.parent] * l.X_parent_joint;
      }
      new_index[k] = static_cast<int>(out.links.size());
      X_new_old[k] = Eigen::Isometry3d::Identity();
      out.links.push_back(std::move(n));
      members.emplace_back();
    } else {
      new_index[k] = new_index[l.parent];
      X_new_old[k] = X_new_old[l.parent] * l.X_parent_joint;
    }
    const Eigen::Isometry3d& X = X_new_old[k];
    members[new_index[k]].push_back(
        {l.mass, X * l.p_link_com, X.linear() * l.I_com * X.linear().transpose()});
    for (CollisionShape shape : l.shapes) {
      shape.X_link_shape = X * shape.X_link_shape;
      out.links[new_index[k]].shapes.push_back(std::move(shape));
    }
  }
  for (std::size_t n = 0; n < out.links.size(); ++n) {
    const std::vector<Member>& ms = members[n];
    if (ms.size() == 1) continue;  // nothing merged: keep the link's own values exactly
    double m = 0;
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (const Member& x : ms) {
      m += x.mass;
      c += x.mass * x.com;
    }
    c /= m;
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const Member& x : ms) {
      const Eigen::Vector3d d = x.com - c;
      I += x.I + x.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
    }
    out.links[n].mass = m;
    out.links[n].p_link_com = c;
    out.links[n].I_com = I;
  }
  for (int i = 0; i < 12; ++i) out.motor_links[i] = new_index[model.motor_links[i]];
  out.trunk_link = new_index[model.trunk_link];
  for (int f = 0; f < 4; ++f) {
    const int foot = model.foot_links[f];
    out.foot_links[f] = new_index[foot];
    const std::vector<CollisionShape>& shapes = out.links[out.foot_links[f]].shapes;
    for (std::size_t i = 0; i < shapes.size(); ++i)
      if (shapes[i].source_link == model.links[foot].name) out.foot_shapes[f] = static_cast<int>(i);
  }
  return out;
}

bool operator==(const CollisionShape& a, const CollisionShape& b) {
  return a.kind == b.kind && a.size == b.size && a.X_link_shape.matrix() == b.X_link_shape.matrix() &&
         a.source_link == b.source_link;
}

bool operator==(const ModelLink& a, const ModelLink& b) {
  return a.name == b.name && a.parent == b.parent && a.joint_name == b.joint_name &&
         a.joint_type == b.joint_type && a.X_parent_joint.matrix() == b.X_parent_joint.matrix() &&
         a.axis == b.axis && a.lower == b.lower && a.upper == b.upper && a.effort == b.effort &&
         a.mass == b.mass && a.p_link_com == b.p_link_com && a.I_com == b.I_com && a.shapes == b.shapes;
}

bool operator==(const A1Model& a, const A1Model& b) {
  return a.links == b.links && a.motor_links == b.motor_links && a.foot_links == b.foot_links &&
         a.foot_shapes == b.foot_shapes && a.trunk_link == b.trunk_link && a.inertia_mode == b.inertia_mode;
}

}  // namespace gaitsweep::sim
