#pragma once
// The A1 robot description: links, joints, mass properties and collision primitives, parsed once from a URDF
// and then treated as immutable. Every simulation takes it by const reference.

#include <array>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace gaitsweep::sim {

class SelfCollisionAnalyses;  // sim/self_collision.hpp

/// Which inertia tensors the simulation uses.
enum class InertiaMode {
  /// PyBullet's default (no URDF_USE_INERTIA_FROM_FILE): mass and COM from the file; a link whose collision
  /// is exactly one shape at its COM takes that shape's own inertia (the A1's feet: solid spheres), every
  /// other link the diagonal inertia of a solid box the size of its collision AABB.
  pybullet,
  urdf,  ///< the file's full tensors (diagonalised into a rotated COM frame).
  aabb,  ///< the AABB box for every link, feet included: gaitsweep 0.1's rule, kept to reproduce its numbers.
};

/// The inertia modes' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 3> enum_names(InertiaMode) {
  return {"pybullet", "urdf", "aabb"};
}

struct CollisionShape {
  enum class Kind { box, sphere, cylinder };
  Kind kind = Kind::box;
  Eigen::Vector3d size =
      Eigen::Vector3d::Zero();  ///< box: full edge lengths; sphere: (r, 0, 0); cylinder: (r, length, 0) [m]
  Eigen::Isometry3d X_link_shape = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
  std::string source_link;  ///< the URDF link it belongs to (differs from its link's name after merging)
};

enum class JointType { fixed, revolute };
/// The joint types the model supports, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 2> enum_names(JointType) {
  return {"fixed", "revolute"};
}

struct ModelLink {
  std::string name;
  int parent = -1;         ///< index of the parent link in A1Model::links, -1 for the root
  std::string joint_name;  ///< joint from the parent; empty for the root
  JointType joint_type = JointType::fixed;
  Eigen::Isometry3d X_parent_joint =
      Eigen::Isometry3d::Identity();                ///< joint (= this link) frame in the parent link frame
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  ///< revolute axis in this link's frame
  double lower = 0.0, upper = 0.0;                  ///< joint limits [rad]
  double effort = 0.0;                              ///< torque limit from the file [N m]
  double mass = 0.0;                                ///< [kg]
  Eigen::Vector3d p_link_com = Eigen::Vector3d::Zero();  ///< centre of mass in the link frame [m]
  Eigen::Matrix3d I_com =
      Eigen::Matrix3d::Zero();  ///< inertia about the COM, link axes [kg m^2], per InertiaMode
  std::vector<CollisionShape> shapes;
};

/// The parsed robot. links[0] is the root; links follow PyBullet's depth-first file order, so links[i + 1]
/// is PyBullet link index i.
struct A1Model {
  std::vector<ModelLink> links;
  std::array<int, 12> motor_links{};  ///< link index of each motor, order FR(hip, thigh, calf), FL, RR, RL
  std::array<int, 4> foot_links{};    ///< link index carrying each foot sphere, order FR, FL, RR, RL
  std::array<int, 4> foot_shapes{};   ///< index of the foot sphere in that link's shapes
  int trunk_link = 0;
  InertiaMode inertia_mode = InertiaMode::pybullet;
  /// Which link pairs can ever touch (sim/self_collision.hpp), attached when the model is loaded for
  /// simulation (default_a1_model, load_a1_model: the shipped geometry's analyses were made when gaitsweep
  /// was built, another file's are made as it loads, ~0.15 s), immutable, shared by its copies. A world of a
  /// model without them (parse_a1_model's), or of a copy whose geometry was edited since, tests every pair
  /// but parent and child, as PyBullet does: the same physics, ~8 % slower.
  std::shared_ptr<const SelfCollisionAnalyses> self_collision;

  [[nodiscard]] double total_mass() const;
  [[nodiscard]] int link_index(std::string_view name) const;  ///< -1 when absent
};

/// Parses URDF text. Throws ModelError naming the problem (malformed XML, missing joint, negative mass, ...).
/// The model has no self-collision analyses (sim::with_self_collision_analyses adds them).
[[nodiscard]] A1Model parse_a1_model(std::string_view urdf_xml, InertiaMode mode = InertiaMode::pybullet);

/// Reads and parses a URDF file, with its self-collision analyses. Throws ModelError when the file is missing
/// or invalid.
[[nodiscard]] A1Model load_a1_model(const std::filesystem::path& urdf_path,
                                    InertiaMode mode = InertiaMode::pybullet);

/// The model shipped in sim/models/a1.urdf (embedded in the library at build time), with its self-collision
/// analyses. Load it once per sweep.
[[nodiscard]] A1Model default_a1_model(InertiaMode mode = InertiaMode::pybullet);

/// The text of sim/models/a1.urdf.
[[nodiscard]] std::string_view embedded_a1_urdf();

/// The same robot: every link, joint, mass property and collision shape, the motor and foot indices and the
/// inertia mode, exactly (the self-collision analyses, which follow from them, aside).
[[nodiscard]] bool operator==(const CollisionShape& a, const CollisionShape& b);
[[nodiscard]] bool operator==(const ModelLink& a, const ModelLink& b);
[[nodiscard]] bool operator==(const A1Model& a, const A1Model& b);

/// A rigid payload fixed to the trunk.
struct Payload {
  double mass = 0.0;                                  ///< [kg], 0..8 in the framework's randomisation
  Eigen::Vector3d p_trunk = Eigen::Vector3d::Zero();  ///< position in the trunk frame [m]
  bool operator==(const Payload&) const = default;
};

/// The model with a point-mass payload merged into the trunk's mass, COM and inertia (a rigid attachment).
[[nodiscard]] A1Model with_payload(const A1Model& model, const Payload& payload);

/// The model with every fixed joint removed: each fixed child is merged into its parent (mass, COM and
/// inertia by the parallel-axis theorem, shapes moved into the parent's frame). For the A1: base + trunk +
/// imu become one root, each foot joins its calf; 13 links instead of 19, the same physics (the prototype
/// measured +20 % speed).
[[nodiscard]] A1Model merge_fixed_links(const A1Model& model);

}  // namespace gaitsweep::sim
