#include "reports/model_json.hpp"

namespace gaitsweep::reports {
namespace {

nlohmann::json vec(const Eigen::Vector3d& v) {
  return {v.x(), v.y(), v.z()};
}

nlohmann::json rotation(const Eigen::Matrix3d& r) {
  nlohmann::json j = nlohmann::json::array();
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) j.push_back(r(i, k));
  return j;
}

const char* kind_name(sim::CollisionShape::Kind k) {
  switch (k) {
    case sim::CollisionShape::Kind::box:
      return "box";
    case sim::CollisionShape::Kind::sphere:
      return "sphere";
    case sim::CollisionShape::Kind::cylinder:
      return "cylinder";
  }
  return "box";
}

}  // namespace

nlohmann::json model_json(const sim::A1Model& model) {
  nlohmann::json links = nlohmann::json::array();
  for (const sim::ModelLink& l : model.links) {
    nlohmann::json shapes = nlohmann::json::array();
    for (const sim::CollisionShape& s : l.shapes)
      shapes.push_back({{"kind", kind_name(s.kind)},
                        {"size", vec(s.size)},
                        {"origin", vec(s.X_link_shape.translation())},
                        {"rotation", rotation(s.X_link_shape.linear())}});
    links.push_back({{"name", l.name},
                     {"parent", l.parent},
                     {"joint", l.joint_type == sim::JointType::revolute ? "revolute" : "fixed"},
                     {"origin", vec(l.X_parent_joint.translation())},
                     {"rotation", rotation(l.X_parent_joint.linear())},
                     {"axis", vec(l.axis)},
                     {"shapes", shapes}});
  }
  return {{"links", links}, {"motor_links", model.motor_links}, {"foot_links", model.foot_links}};
}

nlohmann::json terrain_json(const sim::Terrain& terrain) {
  nlohmann::json boxes = nlohmann::json::array();
  for (const sim::TerrainBox& b : terrain.boxes)
    boxes.push_back({{"center", vec(b.center)}, {"half_extents", vec(b.half_extents)}, {"rpy", vec(b.rpy)}});
  return boxes;
}

}  // namespace gaitsweep::reports
