#include "sim/self_collision.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <queue>
#include <sstream>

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
  std::vector<double> radius;  // of a sphere about each shape's origin holding the shape [m]
};

double bounding_radius(const CollisionShape& s) {
  switch (s.kind) {
    case CollisionShape::Kind::box:
      return s.size.norm() / 2;  // Bullet keeps a box's outer size
    case CollisionShape::Kind::sphere:
      return s.size.x();
    case CollisionShape::Kind::cylinder:  // the prism's corners, plus its hull's outward margin
      return std::hypot(s.size.x(), s.size.y() / 2) + detail::kUrdfMargin;
  }
  return 0.0;
}

LinkShapes link_shapes(const ModelLink& link) {
  LinkShapes out;
  for (const CollisionShape& s : link.shapes) {
    out.shapes.push_back(detail::make_bullet_shape(s));
    out.X_link_shape.push_back(s.X_link_shape);
    out.radius.push_back(bounding_radius(s));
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

struct Box {
  std::vector<double> lo, hi;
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
    std::priority_queue<Box, std::vector<Box>, ByKey> open;
    open.push(Box{lo_, hi_, -std::numeric_limits<double>::infinity()});
    double proven = std::numeric_limits<double>::infinity();
    std::vector<double> q(lo_.size());
    while (!open.empty()) {
      if (v.nodes >= settings_.node_budget) return v;
      Box box = open.top();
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
      open.push(std::move(low));
      open.push(std::move(high));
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
  // turning joint k by up to h_k moves a point by at most h_k times its distance from k's axis, which is at
  // most the shape centre's distance at the box centre, plus the shape's radius, plus what the joints below k
  // already moved it (an axis does not move with the joints below it).
  void add_slack(const Side& s, const std::vector<Eigen::Isometry3d>& X, const Box& box, double& slack,
                 std::vector<double>& per_var) const {
    double side_slack = 0.0;
    const Eigen::Isometry3d& X_end = X.empty() ? Eigen::Isometry3d::Identity() : X.front();
    for (std::size_t sh = 0; sh < s.shapes->shapes.size(); ++sh) {
      const Eigen::Vector3d c = X_end * s.shapes->X_link_shape[sh].translation();
      double moved = 0.0;
      for (std::size_t i = 0; i < s.chain.size(); ++i) {
        if (s.var[i] < 0) continue;
        const auto k = static_cast<std::size_t>(s.var[i]);
        const ModelLink& l = model_.links[static_cast<std::size_t>(s.chain[i])];
        const Eigen::Vector3d u = X[i].linear() * l.axis.normalized();
        const Eigen::Vector3d r = c - X[i].translation();
        const double lever = (r - r.dot(u) * u).norm() + s.shapes->radius[sh] + moved;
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

std::string_view to_string(PairVerdict v) {
  switch (v) {
    case PairVerdict::parent_child:
      return "parent_child";
    case PairVerdict::can_touch:
      return "can_touch";
    case PairVerdict::cannot_touch:
      return "cannot_touch";
    case PairVerdict::undecided:
      return "undecided";
  }
  return "?";
}

int SelfCollisionPairs::count(PairVerdict v) const {
  return static_cast<int>(
      std::count_if(pairs.begin(), pairs.end(), [v](const auto& p) { return p.verdict == v; }));
}

SelfCollisionPairs analyse_self_collision(const A1Model& model, const SelfCollisionSettings& settings) {
  const int n = static_cast<int>(model.links.size());
  std::vector<LinkShapes> shapes;
  shapes.reserve(model.links.size());
  for (const ModelLink& l : model.links) shapes.push_back(link_shapes(l));

  SelfCollisionPairs out;
  out.links = n;
  out.contact_distance = gContactBreakingThreshold + settings.distance_margin;
  out.tested_matrix.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (shapes[static_cast<std::size_t>(a)].shapes.empty() ||
          shapes[static_cast<std::size_t>(b)].shapes.empty())
        continue;
      LinkPairVerdict v{a, b, PairVerdict::parent_child, 0.0, 0};
      if (model.links[static_cast<std::size_t>(a)].parent != b &&
          model.links[static_cast<std::size_t>(b)].parent != a)
        v = PairSearch(model, shapes, a, b, settings, out.contact_distance).run(a, b);
      if (v.tested()) {
        out.tested_matrix[static_cast<std::size_t>(a * n + b)] = 1;
        out.tested_matrix[static_cast<std::size_t>(b * n + a)] = 1;
      }
      out.pairs.push_back(v);
    }
  }
  return out;
}

namespace {

// Everything the analysis reads, exactly (hexadecimal floats).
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

}  // namespace

std::shared_ptr<const SelfCollisionPairs> SelfCollisionMemo::get(const A1Model& model) {
  const std::string key = geometry_key(model);
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_geometry_.find(key);
  if (it == by_geometry_.end())
    it = by_geometry_.emplace(key, std::make_shared<const SelfCollisionPairs>(analyse_self_collision(model)))
             .first;
  return it->second;
}

std::shared_ptr<const SelfCollisionPairs> self_collision_pairs(const A1Model& model) {
  if (model.self_collision_memo) return model.self_collision_memo->get(model);
  return std::make_shared<const SelfCollisionPairs>(analyse_self_collision(model));
}

double link_distance(const A1Model& model, const std::vector<double>& q, int a, int b) {
  std::vector<Eigen::Isometry3d> X(model.links.size(), Eigen::Isometry3d::Identity());
  for (std::size_t k = 1; k < model.links.size(); ++k) {
    const ModelLink& l = model.links[k];
    X[k] = X[static_cast<std::size_t>(l.parent)] * joint_transform(l, q.at(k));
  }
  const LinkShapes sa = link_shapes(model.links.at(static_cast<std::size_t>(a)));
  const LinkShapes sb = link_shapes(model.links.at(static_cast<std::size_t>(b)));
  return shapes_distance(sa, X[static_cast<std::size_t>(a)], sb, X[static_cast<std::size_t>(b)]);
}

}  // namespace gaitsweep::sim
