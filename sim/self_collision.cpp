#include "sim/self_collision.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>
#include <sstream>
#include <stdexcept>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

#include "sim/bullet_shapes.hpp"

namespace gaitsweep::sim {
namespace {

using detail::to_bullet;

// One link's collision shapes as Bullet builds them, in the link frame.
struct LinkShapes {
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<Eigen::Isometry3d> X_link_shape;
  // Per shape, points in the link frame and a radius such that the balls about them hold the shape: a box's
  // (or a cylinder's bounding box's) 8 corners with radius 0, a sphere's centre with its radius.
  std::vector<std::vector<Eigen::Vector3d>> hull;
  std::vector<double> hull_radius;
};

// Bullet's shapes; or, `enclosing`, each cylinder (a 32-gon prism with a 0.001 margin) replaced by the round
// cylinder that holds it, whose GJK support is a formula rather than 64 points: distances to it are never
// larger, so a proof of separation stays a proof (a witness may be one the prism would miss: a pair tested
// more).
LinkShapes link_shapes(const ModelLink& link, bool enclosing) {
  LinkShapes out;
  for (const CollisionShape& s : link.shapes) {
    if (enclosing && s.kind == CollisionShape::Kind::cylinder) {
      const double r = s.size.x() + detail::kUrdfMargin, half = s.size.y() / 2 + detail::kUrdfMargin;
      auto c = std::make_unique<btCylinderShapeZ>(btVector3(r, r, half));
      c->setMargin(0.0);
      out.shapes.push_back(std::move(c));
    } else {
      out.shapes.push_back(detail::make_bullet_shape(s));
    }
    out.X_link_shape.push_back(s.X_link_shape);
    std::vector<Eigen::Vector3d> corners;
    if (s.kind == CollisionShape::Kind::sphere) {
      corners.push_back(s.X_link_shape.translation());
      out.hull_radius.push_back(s.size.x());
    } else {
      const Eigen::Vector3d half =
          s.kind == CollisionShape::Kind::box
              ? Eigen::Vector3d(s.size / 2)
              : Eigen::Vector3d(s.size.x() + detail::kUrdfMargin, s.size.x() + detail::kUrdfMargin,
                                s.size.y() / 2 + detail::kUrdfMargin);
      for (int c = 0; c < 8; ++c)
        corners.push_back(s.X_link_shape * Eigen::Vector3d((c & 1) ? half.x() : -half.x(),
                                                           (c & 2) ? half.y() : -half.y(),
                                                           (c & 4) ? half.z() : -half.z()));
      out.hull_radius.push_back(0.0);
    }
    out.hull.push_back(std::move(corners));
  }
  return out;
}

// Distance between two shape sets placed by X_a and X_b: GJK on the shapes' cores, less both margins.
double shapes_distance(const LinkShapes& a, const Eigen::Isometry3d& X_a, const LinkShapes& b,
                       const Eigen::Isometry3d& X_b) {
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < a.shapes.size(); ++i) {
    const auto* sa = static_cast<const btConvexShape*>(a.shapes[i].get());
    const Eigen::Isometry3d Xa = X_a * a.X_link_shape[i];
    for (std::size_t j = 0; j < b.shapes.size(); ++j) {
      const auto* sb = static_cast<const btConvexShape*>(b.shapes[j].get());
      const Eigen::Isometry3d Xb = X_b * b.X_link_shape[j];
      Eigen::Vector3d guess = Xb.translation() - Xa.translation();
      if (guess.squaredNorm() < 1e-12) guess = Eigen::Vector3d::UnitX();
      btGjkEpaSolver2::sResults r;
      const bool ok =
          btGjkEpaSolver2::SignedDistance(sa, to_bullet(Xa), sb, to_bullet(Xb), to_bullet(guess), r);
      // A failed GJK/EPA means touching or overlapping: count it as a contact (the safe side).
      const double d = ok ? r.distance - sa->getMargin() - sb->getMargin() : -1.0;
      best = std::min(best, d);
    }
  }
  return best;
}

Eigen::Isometry3d joint_transform(const ModelLink& l, double q) {
  if (l.joint_type == JointType::fixed) return l.X_parent_joint;
  return l.X_parent_joint * Eigen::AngleAxisd(q, l.axis.normalized());
}

// The links between one end of a pair and the common ancestor, end first, and what their joints may do.
struct Side {
  std::vector<int> chain;  // end link first, up to the child of the common ancestor
  std::vector<int> var;    // per chain entry: index into the box, -1 for a fixed joint
  const LinkShapes* shapes = nullptr;
};

// What the centre of a box tells: the shapes' distance there, the most any angle in the box can change it,
// and which joint contributes most to that.
struct Bound {
  double distance = 0.0;
  double slack = 0.0;
  std::size_t widest = 0;
};

// Joints between the two links of a pair the search handles; a pair with more is left undecided (tested).
constexpr std::size_t kMaxJoints = 16;

struct Box {
  std::array<double, kMaxJoints> lo{}, hi{};
  double key = 0.0;  // lower bound of the distance inherited from the parent box
};

struct ByKey {
  bool operator()(const Box& x, const Box& y) const { return x.key > y.key; }
};

class PairSearch {
 public:
  PairSearch(const A1Model& m, const std::vector<LinkShapes>& shapes, int a, int b,
             const SelfCollisionSettings& s, double contact)
      : model_(m), settings_(s), contact_(contact) {
    std::vector<int> up_a = ancestors(a), up_b = ancestors(b);
    int common = -1;
    for (int x : up_a)
      if (std::find(up_b.begin(), up_b.end(), x) != up_b.end()) {
        common = x;
        break;
      }
    side_[0] = side(up_a, common, shapes[static_cast<std::size_t>(a)]);
    side_[1] = side(up_b, common, shapes[static_cast<std::size_t>(b)]);
  }

  LinkPairVerdict run(int a, int b) {
    LinkPairVerdict v{a, b, PairVerdict::undecided, 0.0, 0};
    if (lo_.size() > kMaxJoints) return v;
    std::priority_queue<Box, std::vector<Box>, ByKey> open;
    Box root;
    std::copy(lo_.begin(), lo_.end(), root.lo.begin());
    std::copy(hi_.begin(), hi_.end(), root.hi.begin());
    root.key = -std::numeric_limits<double>::infinity();
    open.push(root);
    double proven = std::numeric_limits<double>::infinity();
    std::vector<double> q(lo_.size());
    while (!open.empty()) {
      if (v.nodes >= settings_.node_budget) return v;
      const Box box = open.top();
      open.pop();
      ++v.nodes;
      for (std::size_t k = 0; k < q.size(); ++k) q[k] = 0.5 * (box.lo[k] + box.hi[k]);
      const Bound bound = bound_at(q, box);
      if (bound.distance <= contact_) {
        v.verdict = PairVerdict::can_touch;
        v.distance = bound.distance;
        return v;
      }
      const double lower = bound.distance - bound.slack;
      if (lower > contact_) {
        proven = std::min(proven, lower);
        continue;
      }
      Box low = box, high = box;
      low.hi[bound.widest] = high.lo[bound.widest] = q[bound.widest];
      low.key = high.key = lower;
      open.push(low);
      open.push(high);
    }
    v.verdict = PairVerdict::cannot_touch;
    v.distance = proven;
    return v;
  }

 private:
  std::vector<int> ancestors(int k) const {
    std::vector<int> out;
    for (; k >= 0; k = model_.links[static_cast<std::size_t>(k)].parent) out.push_back(k);
    return out;
  }

  // Registers the side's revolute joints as dimensions of the box of joint angles.
  Side side(const std::vector<int>& up, int common, const LinkShapes& shapes) {
    Side s;
    s.shapes = &shapes;
    for (int k : up) {
      if (k == common) break;
      const ModelLink& l = model_.links[static_cast<std::size_t>(k)];
      s.chain.push_back(k);
      if (l.joint_type != JointType::revolute) {
        s.var.push_back(-1);
        continue;
      }
      s.var.push_back(static_cast<int>(lo_.size()));
      const double w = settings_.joint_margin;
      double lo = l.lower - w, hi = l.upper + w;
      if (!(l.lower <= l.upper) || hi - lo >= 2 * std::numbers::pi)
        lo = -std::numbers::pi, hi = std::numbers::pi;
      lo_.push_back(lo);
      hi_.push_back(hi);
    }
    return s;
  }

  // Frames of the side's chain links in the common ancestor's frame, end link first.
  void place(const Side& s, const std::vector<double>& q, std::vector<Eigen::Isometry3d>& X) const {
    X.resize(s.chain.size());
    Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
    for (std::size_t i = s.chain.size(); i-- > 0;) {
      const ModelLink& l = model_.links[static_cast<std::size_t>(s.chain[i])];
      acc = acc * joint_transform(l, s.var[i] >= 0 ? q[static_cast<std::size_t>(s.var[i])] : 0.0);
      X[i] = acc;
    }
  }

  // The most a side's shapes can move while its joints sweep the box, joint by joint from the end link up:
  // turning joint k by up to h_k moves a point by at most h_k times its distance from k's axis. At the box
  // centre that distance is largest at a corner of the shape (distance to a line is convex), and the joints
  // below k can only have added what they moved it (an axis does not move with the joints below it).
  void add_slack(const Side& s, const std::vector<Eigen::Isometry3d>& X, const Box& box, double& slack,
                 std::vector<double>& per_var) const {
    double side_slack = 0.0;
    const Eigen::Isometry3d& X_end = X.empty() ? Eigen::Isometry3d::Identity() : X.front();
    for (std::size_t sh = 0; sh < s.shapes->shapes.size(); ++sh) {
      double moved = 0.0;
      for (std::size_t i = 0; i < s.chain.size(); ++i) {
        if (s.var[i] < 0) continue;
        const auto k = static_cast<std::size_t>(s.var[i]);
        const ModelLink& l = model_.links[static_cast<std::size_t>(s.chain[i])];
        const Eigen::Vector3d u = X[i].linear() * l.axis.normalized();
        double far = 0.0;
        for (const Eigen::Vector3d& p : s.shapes->hull[sh]) {
          const Eigen::Vector3d r = X_end * p - X[i].translation();
          far = std::max(far, (r - r.dot(u) * u).norm());
        }
        const double lever = far + s.shapes->hull_radius[sh] + moved;
        const double term = lever * 0.5 * (box.hi[k] - box.lo[k]);
        per_var[k] = std::max(per_var[k], term);
        moved += term;
      }
      side_slack = std::max(side_slack, moved);
    }
    slack += side_slack;
  }

  Bound bound_at(const std::vector<double>& q, const Box& box) {
    place(side_[0], q, X_[0]);
    place(side_[1], q, X_[1]);
    const Eigen::Isometry3d& Xa = X_[0].empty() ? Eigen::Isometry3d::Identity() : X_[0].front();
    const Eigen::Isometry3d& Xb = X_[1].empty() ? Eigen::Isometry3d::Identity() : X_[1].front();
    Bound b;
    per_var_.assign(q.size(), 0.0);
    add_slack(side_[0], X_[0], box, b.slack, per_var_);
    add_slack(side_[1], X_[1], box, b.slack, per_var_);
    b.widest =
        static_cast<std::size_t>(std::max_element(per_var_.begin(), per_var_.end()) - per_var_.begin());
    b.distance = shapes_distance(*side_[0].shapes, Xa, *side_[1].shapes, Xb);
    return b;
  }

  const A1Model& model_;
  SelfCollisionSettings settings_;
  double contact_;
  Side side_[2];
  std::vector<double> lo_, hi_;
  std::vector<Eigen::Isometry3d> X_[2];
  std::vector<double> per_var_;
};

}  // namespace

int SelfCollisionPairs::count(PairVerdict v) const {
  return static_cast<int>(
      std::count_if(pairs.begin(), pairs.end(), [v](const auto& p) { return p.verdict == v; }));
}

bool SelfCollisionPairs::tests(int a, int b) const {
  const int lo = std::min(a, b), hi = std::max(a, b);
  // The pairs come in the order the analysis makes them (a ascending, then b), so a binary search finds one.
  const auto it = std::lower_bound(pairs.begin(), pairs.end(), std::pair{lo, hi},
                                   [](const LinkPairVerdict& v, const std::pair<int, int>& k) {
                                     return std::pair{v.a, v.b} < k;
                                   });
  return it == pairs.end() || it->a != lo || it->b != hi || it->verdict != PairVerdict::cannot_touch;
}

SelfCollisionPairs analyse_self_collision(const A1Model& model, const SelfCollisionSettings& settings) {
  SelfCollisionPairs out;
  out.links = static_cast<int>(model.links.size());
  std::vector<LinkShapes> shapes;
  for (const ModelLink& l : model.links) shapes.push_back(link_shapes(l, true));
  // Bullet keeps contact points up to gContactBreakingThreshold apart, or (btCollisionDispatcher's relative
  // threshold, its default) that times the smaller of the two compounds' angular motion discs (the bounding
  // sphere of their AABB about the COM, |centre| + radius). A disc is at most sqrt(6) times the compound's
  // reach from its COM, taken as twice the shapes' reach from the link origin (the COM lies within their
  // reach).
  double reach = 0.0;
  for (const LinkShapes& l : shapes)
    for (std::size_t sh = 0; sh < l.hull.size(); ++sh)
      for (const Eigen::Vector3d& p : l.hull[sh]) reach = std::max(reach, p.norm() + l.hull_radius[sh]);
  const double disc = std::sqrt(6.0) * 2.0 * reach;
  out.contact_distance = gContactBreakingThreshold * std::max(1.0, disc) + settings.distance_margin;
  for (int a = 0; a < out.links; ++a)
    for (int b = a + 1; b < out.links; ++b) {
      const ModelLink &la = model.links[static_cast<std::size_t>(a)],
                      &lb = model.links[static_cast<std::size_t>(b)];
      if (la.shapes.empty() || lb.shapes.empty()) continue;
      if (la.parent == b || lb.parent == a)
        out.pairs.push_back({a, b, PairVerdict::parent_child, 0.0, 0});
      else
        out.pairs.push_back(PairSearch(model, shapes, a, b, settings, out.contact_distance).run(a, b));
    }
  return out;
}

std::string geometry_key(const A1Model& model) {
  std::ostringstream o;
  o << std::hexfloat;
  auto put = [&o](const Eigen::Isometry3d& X) {
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) o << X.matrix()(r, c) << ',';
  };
  for (const ModelLink& l : model.links) {
    o << l.parent << ';' << static_cast<int>(l.joint_type) << ';' << l.lower << ';' << l.upper << ';'
      << l.axis.x() << ',' << l.axis.y() << ',' << l.axis.z() << ';';
    put(l.X_parent_joint);
    for (const CollisionShape& s : l.shapes) {
      o << '[' << static_cast<int>(s.kind) << ';' << s.size.x() << ',' << s.size.y() << ',' << s.size.z()
        << ';';
      put(s.X_link_shape);
      o << ']';
    }
    o << '|';
  }
  return o.str();
}

SelfCollisionAnalyses::SelfCollisionAnalyses(const A1Model& model, const SelfCollisionSettings& settings) {
  by_geometry_.emplace_back(geometry_key(model), analyse_self_collision(model, settings));
  const A1Model merged = merge_fixed_links(model);
  std::string key = geometry_key(merged);
  if (key != by_geometry_.front().first)  // a model without fixed joints merges into itself
    by_geometry_.emplace_back(std::move(key), analyse_self_collision(merged, settings));
}

const SelfCollisionPairs* SelfCollisionAnalyses::find(const A1Model& model) const {
  const std::string key = geometry_key(model);
  for (const auto& [geometry, pairs] : by_geometry_)
    if (geometry == key) return &pairs;
  return nullptr;
}

A1Model with_self_collision_analyses(A1Model model) {
  model.self_collision = std::make_shared<const SelfCollisionAnalyses>(model);
  return model;
}

double link_distance(const A1Model& model, const std::vector<double>& q, int a, int b) {
  std::vector<Eigen::Isometry3d> X(model.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t k = 1; k < model.links.size(); ++k) {
    const ModelLink& l = model.links[k];
    X[k] = X[static_cast<std::size_t>(l.parent)] * joint_transform(l, q.at(k));
  }
  const LinkShapes sa = link_shapes(model.links.at(static_cast<std::size_t>(a)), false);
  const LinkShapes sb = link_shapes(model.links.at(static_cast<std::size_t>(b)), false);
  return shapes_distance(sa, X[static_cast<std::size_t>(a)], sb, X[static_cast<std::size_t>(b)]);
}

}  // namespace gaitsweep::sim
