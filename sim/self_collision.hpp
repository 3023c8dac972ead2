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
// after the node budget counts as one that can touch.

#include <array>
#include <map>
#include <memory>
#include <mutex>
#include <string>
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
  /// A world's filter tests a pair this many times before it judges it: a proof can take a few ms, worth it
  /// only for pairs that stay near each other. Bullet asks both links of a pair at every step their bounding
  /// boxes overlap, so 2000 asks are 1000 such steps. The physics is the same either way.
  int asks_before_judging = 2000;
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
};

/// The analysis above for every pair of any model (PyBullet's layout or merged links): ~0.07 s for the A1.
[[nodiscard]] SelfCollisionPairs analyse_self_collision(const A1Model& model,
                                                        const SelfCollisionSettings& settings = {});

/// The same analysis, one pair at a time, for a world: Bullet asks about a pair only while the pair's
/// bounding boxes overlap, and the filter judges it once it has been asked asks_before_judging times (by any
/// world of the model), so only pairs that stay near each other cost a proof. Thread-safe; the verdicts do
/// not depend on the order pairs are asked in, and skipping a pair or testing it gives the same physics.
class SelfCollisionFilter {
 public:
  explicit SelfCollisionFilter(const A1Model& model, const SelfCollisionSettings& settings = {});
  ~SelfCollisionFilter();
  SelfCollisionFilter(const SelfCollisionFilter&) = delete;
  SelfCollisionFilter& operator=(const SelfCollisionFilter&) = delete;

  /// Whether Bullet must test model links a and b (either order) for contact, and whether that answer is
  /// final (the pair is judged) or holds only until the pair has been asked enough to be judged.
  struct Answer {
    bool test = true;
    bool final = false;
  };
  [[nodiscard]] Answer ask(int a, int b) const;
  /// The pair's verdict, judging it now if nobody asked before. Throws std::out_of_range for a bad pair.
  [[nodiscard]] LinkPairVerdict verdict(int a, int b) const;
  /// Judges every pair of links with shapes now, instead of when worlds come to ask (a benchmark does, so
  /// that no timed run pays for proofs).
  void judge_all() const;
  /// The pairs judged so far, in the order they were asked about.
  [[nodiscard]] std::vector<LinkPairVerdict> judged() const;
  [[nodiscard]] int links() const;
  [[nodiscard]] double contact_distance() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The filters of one parsed model and of the models derived from it (with a payload, with merged links),
/// each keyed by the geometry it was made from, so a copy that was changed afterwards gets its own. Shared by
/// the copies of an A1Model; thread-safe.
class SelfCollisionMemo {
 public:
  [[nodiscard]] std::shared_ptr<const SelfCollisionFilter> get(const A1Model& model);

 private:
  std::mutex mutex_;
  std::map<std::string, std::shared_ptr<const SelfCollisionFilter>> by_geometry_;
};

/// The model's filter, from its memo when it has one (a parsed model does), so that the worlds of one model
/// share their verdicts.
[[nodiscard]] std::shared_ptr<const SelfCollisionFilter> self_collision_filter(const A1Model& model);

/// The distance between two links' collision shapes with the given joint angles (one per model link, 0 for
/// fixed joints and the root) [m], Bullet's GJK with margins; negative when they overlap. For tests.
[[nodiscard]] double link_distance(const A1Model& model, const std::vector<double>& q, int a, int b);

}  // namespace gaitsweep::sim
