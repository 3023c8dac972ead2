#pragma once
// Which pairs of the robot's links can ever touch each other. PyBullet's self-collision tests every pair of
// links but parent and child; most of those pairs cannot meet whatever the joints do (a thigh and its own
// foot, two hips of one side...), yet Bullet tests them at every step. This analysis proves, from the
// collision shapes and the joint ranges alone, which pairs can never come within Bullet's contact distance,
// so that the world skips only those: every pair that can ever make a contact is still tested.
//
// The proof is a branch and bound over the box of joint angles between the two links: at the box's centre the
// shapes are a distance d apart (Bullet's own GJK on Bullet's shapes, margins included), and no joint angle
// in the box can move a shape point by more than sum_j rho_j h_j (rho_j: the farthest a shape point can be
// from joint j's axis, joints below j included; h_j: the box's half-width in joint j). A box with d - sum_j
// rho_j h_j above the contact distance holds no contact; a centre closer than the contact distance is a
// witness that the pair can touch; any other box is halved along its widest term. A pair still undecided
// after the node budget counts as one that can touch. The analysis runs once, when the model is loaded
// (SelfCollisionAnalyses); a world only looks its pairs up.

#include <array>
#include <string>
#include <utility>
#include <vector>

#include "sim/a1_model.hpp"

namespace gaitsweep::sim {

struct SelfCollisionSettings {
  /// Added to the farthest Bullet keeps a contact point (gContactBreakingThreshold, 0.02 m, for links under
  /// ~0.2 m from their origin; more for larger ones): a pair is kept when its shapes can come closer than the
  /// sum [m].
  double distance_margin = 0.01;
  /// Joint ranges are widened by this on either side, since limits are constraints a hard fall can push
  /// past [rad].
  double joint_margin = 0.1;
  int node_budget = 1000;  ///< boxes evaluated per pair before it is declared undecided (then tested)
};

enum class PairVerdict {
  parent_child,  ///< never tested, as in PyBullet (btMultiBodyLinkCollider's rule)
  can_touch,     ///< a configuration in range brings the shapes within the contact distance
  cannot_touch,  ///< proven: no configuration in range does
  undecided,     ///< the node budget ran out first; treated as can_touch
};

/// The verdicts' names, in enumerator order (engine/enum_names.hpp).
constexpr std::array<std::string_view, 4> enum_names(PairVerdict) {
  return {"parent_child", "can_touch", "cannot_touch", "undecided"};
}

struct LinkPairVerdict {
  int a = 0, b = 0;  ///< model link indices, a < b
  PairVerdict verdict = PairVerdict::undecided;
  /// can_touch: the witness's shape distance; cannot_touch: the proven lower bound on it over all joint
  /// angles in range [m] (negative: penetration).
  double distance = 0.0;
  int nodes = 0;  ///< boxes evaluated
  [[nodiscard]] bool tested() const {
    return verdict == PairVerdict::can_touch || verdict == PairVerdict::undecided;
  }
};

/// Every pair of links that both have collision shapes, with its verdict.
struct SelfCollisionPairs {
  int links = 0;
  double contact_distance = 0.0;  ///< the distance the analysis proved against [m]
  std::vector<LinkPairVerdict> pairs;
  [[nodiscard]] int count(PairVerdict v) const;
  /// Whether a world must test links a and b (either order) for contact: false only for a pair proven
  /// apart (parent and child are Bullet's own rule, left to it). A pair the analysis did not judge (a link
  /// without shapes, an index past the model's links) is tested.
  [[nodiscard]] bool tests(int a, int b) const;
};

/// The analysis above for every pair of any model (PyBullet's layout or merged links): ~0.09 s for the A1's
/// 19 links, ~0.06 s for its 13 merged ones.
[[nodiscard]] SelfCollisionPairs analyse_self_collision(const A1Model& model,
                                                        const SelfCollisionSettings& settings = {});

/// A model's analyses, made once when it is loaded for simulation and never changed: its own layout's and
/// merge_fixed_links's (a world may simulate either), each kept with the geometry it was made from
/// (everything the analysis reads), so that a copy edited afterwards finds none and is tested pair by pair.
class SelfCollisionAnalyses {
 public:
  /// Each analysis with the geometry_key of the model it was made from.
  using ByGeometry = std::vector<std::pair<std::string, SelfCollisionPairs>>;
  /// Analyses `model`'s layout and its merged one (~0.15 s for the A1).
  explicit SelfCollisionAnalyses(const A1Model& model, const SelfCollisionSettings& settings = {});
  /// Analyses made before (the shipped model's, made when gaitsweep was built: sim/load_model.cpp).
  explicit SelfCollisionAnalyses(ByGeometry by_geometry) : by_geometry_(std::move(by_geometry)) {}
  /// The analysis of `model`'s geometry (a payload moves no shape), or null when it is none of them.
  [[nodiscard]] const SelfCollisionPairs* find(const A1Model& model) const;
  [[nodiscard]] const ByGeometry& by_geometry() const { return by_geometry_; }

 private:
  ByGeometry by_geometry_;
};

/// Everything the analysis reads of a model, exactly (links' parents, joint types, ranges, axes and frames;
/// shapes' kinds, sizes and frames, in hexadecimal floats): two models with the same key have the same
/// analysis.
[[nodiscard]] std::string geometry_key(const A1Model& model);

/// The model with its analyses attached (A1Model::self_collision), made now.
[[nodiscard]] A1Model with_self_collision_analyses(A1Model model);

/// The distance between two links' collision shapes with the given joint angles (one per model link, 0 for
/// fixed joints and the root) [m], Bullet's GJK with margins; negative when they overlap. For tests.
[[nodiscard]] double link_distance(const A1Model& model, const std::vector<double>& q, int a, int b);

}  // namespace gaitsweep::sim
