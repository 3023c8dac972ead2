#include "sim/bullet_world.hpp"

#include <cmath>
#include <sstream>
#include <vector>

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <LinearMath/btScalar.h>
#include <btBulletDynamicsCommon.h>
#include <Eigen/Eigenvalues>

#include "sim/bullet_shapes.hpp"
#include "sim/model_error.hpp"
#include "sim/self_collision.hpp"

namespace gaitsweep::sim {
namespace {

using detail::kUrdfMargin;
using detail::to_bullet;
using detail::to_eigen;

btQuaternion bt_quat(const Eigen::Matrix3d& R) {
  const Eigen::Quaterniond q(R);
  return btQuaternion(q.x(), q.y(), q.z(), q.w());
}

// COM frame of a link (btMultiBody link frames are principal COM frames) and its diagonal inertia.
struct ComFrame {
  Eigen::Isometry3d X_link_com = Eigen::Isometry3d::Identity();
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();
};

ComFrame principal_com_frame(const ModelLink& link) {
  ComFrame f;
  f.X_link_com.translation() = link.p_link_com;
  const Eigen::Matrix3d& I = link.I_com;
  const double off = std::abs(I(0, 1)) + std::abs(I(0, 2)) + std::abs(I(1, 2));
  if (off == 0.0) {  // already diagonal: keep the link axes (a degenerate spectrum would give arbitrary axes)
    f.inertia = I.diagonal();
    return f;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig_solver(I);
  Eigen::Matrix3d R = eig_solver.eigenvectors();
  if (R.determinant() < 0) R.col(2) = -R.col(2);
  f.X_link_com.linear() = R;
  f.inertia = eig_solver.eigenvalues();
  return f;
}

// A link collider that also skips the pairs of its multibody that can never touch (sim/self_collision.hpp).
// Bullet asks it before each narrowphase test, as it asks btMultiBodyLinkCollider for parent and child, so a
// skipped pair stays in the broadphase exactly as a parent-child pair does.
class PrunedLinkCollider final : public btMultiBodyLinkCollider {
 public:
  /// pairs: the model's analysis (A1Model::self_collision), or null to test every pair Bullet would.
  PrunedLinkCollider(btMultiBody* body, int link, const SelfCollisionPairs* pairs)
      : btMultiBodyLinkCollider(body, link), skip_(static_cast<std::size_t>(body->getNumLinks() + 1), false) {
    if (pairs)  // model link = multibody link + 1
      for (int other = 0; other <= body->getNumLinks(); ++other)
        skip_[static_cast<std::size_t>(other)] = !pairs->tests(link + 1, other);
  }

  bool checkCollideWithOverride(const btCollisionObject* other) const override {
    const btMultiBodyLinkCollider* o = btMultiBodyLinkCollider::upcast(other);
    if (o && o->m_multiBody == m_multiBody && skip_[static_cast<std::size_t>(o->m_link + 1)]) return false;
    return btMultiBodyLinkCollider::checkCollideWithOverride(other);
  }

 private:
  std::vector<bool> skip_;  // per link of this multibody (model index): a pair proven never to touch
};

// Bullet's multibody world without the "interpolation" transforms it predicts before collision detection.
// Those transforms (btMultiBody::predictPositionsMultiDof, then each link collider's interpolation world
// transform) feed only continuous collision detection and motion states, which rigid bodies use; a
// multibody's link colliders are collided at their world transforms, so nothing this world simulates reads
// them.
class MultiBodyWorld final : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;

 protected:
  void predictUnconstraintMotion(btScalar dt) override {
    btDiscreteDynamicsWorld::predictUnconstraintMotion(dt);  // rigid bodies (none but static ones here)
  }
};

// The robot's joint limits, entered in the world as one constraint. Bullet sorts a world's multibody
// constraints by island before each step, and all of a robot's are in its island, so the sort only permutes
// them (btAlignedObjectArray's quicksort with equal keys); this constraint makes each limit's rows in that
// same permuted order, so the solver sees the very rows it would see with every limit entered on its own.
// What it saves is the world's per-step handling of twelve constraints: the sort, the island look-ups, the
// unions.
class JointLimits final : public btMultiBodyConstraint {
 public:
  JointLimits(btMultiBody* body, std::vector<btMultiBodyConstraint*> limits)
      : btMultiBodyConstraint(body, body, -1, -1, 0, true, MULTIBODY_CONSTRAINT_LIMIT) {
    struct SameIsland {
      bool operator()(int, int) const { return false; }
    };
    btAlignedObjectArray<int> order;
    for (int i = 0; i < static_cast<int>(limits.size()); ++i) order.push_back(i);
    order.quickSort(SameIsland{});
    for (int i = 0; i < order.size(); ++i) limits_.push_back(limits[static_cast<std::size_t>(order[i])]);
  }

  void finalizeMultiDof() override {
    for (btMultiBodyConstraint* l : limits_) l->finalizeMultiDof();
  }
  int getIslandIdA() const override { return limits_.empty() ? -1 : limits_.front()->getIslandIdA(); }
  int getIslandIdB() const override { return limits_.empty() ? -1 : limits_.front()->getIslandIdB(); }
  void createConstraintRows(btMultiBodyConstraintArray& rows, btMultiBodyJacobianData& data,
                            const btContactSolverInfo& info) override {
    for (btMultiBodyConstraint* l : limits_) l->createConstraintRows(rows, data, info);
  }
  void debugDraw(btIDebugDraw*) override {}

 private:
  std::vector<btMultiBodyConstraint*> limits_;  // in the order the world's sort would put them
};

}  // namespace

// What restore() needs: the multibody's coordinates and rates, exactly as Bullet stores them.
struct BulletSnapshot final : WorldSnapshot {
  SimState state;
  btVector3 base_pos, base_vel, base_omega;
  btQuaternion world_to_base;
  std::vector<btScalar> joint_pos, joint_vel;  // per multibody link (0 for fixed links)
};

struct BulletWorld::Impl {
  WorldConfig config;
  A1Model model;  // with the payload merged

  btDefaultCollisionConfiguration collision_config;
  btCollisionDispatcher dispatcher{&collision_config};
  btDbvtBroadphase broadphase;
  btMultiBodyConstraintSolver solver;
  MultiBodyWorld world{&dispatcher, &broadphase, &solver, &collision_config};

  std::unique_ptr<btMultiBody> body;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits;
  std::unique_ptr<JointLimits> joint_limits;  // `limits` as one constraint (WorldConfig::group_joint_limits)
  std::vector<btMultiBodyConstraint*> entered;  // what the world holds: joint_limits, or each of `limits`
  std::vector<std::unique_ptr<btCollisionObject>> statics;

  std::vector<ComFrame> com;                    // per model link
  std::array<int, 12> motor_mb{};               // btMultiBody link index per motor
  std::array<int, 4> foot_mb{};                 // btMultiBody link index per foot
  std::array<int, 4> foot_child{};              // the foot sphere's index in its link's compound
  std::array<Eigen::Vector3d, 4> p_com_foot{};  // foot-sphere centre in its link's COM frame
  Eigen::Isometry3d X_com_base = Eigen::Isometry3d::Identity();  // base link frame in the base COM frame

  SimState state;
  std::unique_ptr<BulletSnapshot> initial;
  Eigen::Vector3d base_force = Eigen::Vector3d::Zero();  // world frame, at the base COM [N]
  int last_iterations = -1;
  btAlignedObjectArray<btQuaternion> scratch_q;
  btAlignedObjectArray<btVector3> scratch_m;
  btAlignedObjectArray<btSolverAnalyticsData> analytics;

  Impl(const A1Model& m, const WorldConfig& c)
      : config(c),
        model(c.merge_fixed_links ? merge_fixed_links(with_payload(m, c.payload))
                                  : with_payload(m, c.payload)) {
    validate(c);
    configure_solver();
    build_ground();
    build_robot();
    read_state();
    state.t = 0.0;
    initial = take_snapshot();
  }

  ~Impl() {
    for (btMultiBodyConstraint* c : entered) world.removeMultiBodyConstraint(c);
    if (body) world.removeMultiBody(body.get());
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& s : statics) world.removeCollisionObject(s.get());
  }

  void configure_solver() {
    btContactSolverInfo& info = world.getSolverInfo();
    info.m_numIterations = config.solver.iterations;
    info.m_erp2 = config.solver.erp2;
    info.m_frictionERP = config.solver.friction_erp;
    info.m_warmstartingFactor = config.solver.warmstarting_factor;
    info.m_leastSquaresResidualThreshold = config.solver.residual_threshold;
    info.m_linearSlop = config.solver.linear_slop;
    info.m_minimumSolverBatchSize = 0;
    info.m_reportSolverAnalytics = config.count_solver_iterations ? 1 : 0;
    broadphase.setVelocityPrediction(0);
    world.setGravity(btVector3(0, 0, config.gravity));
  }

  btCollisionShape* own(std::unique_ptr<btCollisionShape> s) {
    shapes.push_back(std::move(s));
    return shapes.back().get();
  }

  void add_static_box(const Eigen::Vector3d& center, const Eigen::Vector3d& half,
                      const Eigen::Vector3d& rpy) {
    auto* shape = own(std::make_unique<btBoxShape>(to_bullet(half)));
    shape->setMargin(kUrdfMargin);
    auto obj = std::make_unique<btCollisionObject>();
    obj->setCollisionShape(shape);
    const Eigen::Matrix3d R = (Eigen::AngleAxisd(rpy.z(), Eigen::Vector3d::UnitZ()) *
                               Eigen::AngleAxisd(rpy.y(), Eigen::Vector3d::UnitY()) *
                               Eigen::AngleAxisd(rpy.x(), Eigen::Vector3d::UnitX()))
                                  .toRotationMatrix();
    Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
    X.linear() = R;
    X.translation() = center;
    obj->setWorldTransform(to_bullet(X));
    obj->setFriction(config.ground_friction);
    obj->setRestitution(0);
    world.addCollisionObject(obj.get(), btBroadphaseProxy::StaticFilter,
                             btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    statics.push_back(std::move(obj));
  }

  void build_ground() {
    // The framework's plane.urdf at (80, 0, 0): a 200 x 200 x 10 m box whose top face is z = 0.
    add_static_box({80, 0, -5}, {100, 100, 5}, Eigen::Vector3d::Zero());
    for (const TerrainBox& b : config.terrain.boxes) add_static_box(b.center, b.half_extents, b.rpy);
  }

  void build_robot() {
    const int n = static_cast<int>(model.links.size());
    com.resize(n);
    for (int k = 0; k < n; ++k) com[k] = principal_com_frame(model.links[k]);

    const ModelLink& root = model.links[0];
    body = std::make_unique<btMultiBody>(n - 1, root.mass, to_bullet(com[0].inertia), false, false);
    for (int k = 1; k < n; ++k) {
      const ModelLink& l = model.links[k];
      const int p = l.parent;
      const Eigen::Isometry3d offset_a =
          com[p].X_link_com.inverse() * l.X_parent_joint;              // joint in parent COM
      const Eigen::Isometry3d offset_b = com[k].X_link_com.inverse();  // link in own COM
      const btQuaternion rot_parent_to_this = bt_quat(offset_b.linear() * offset_a.linear().transpose());
      const btVector3 parent_com_to_pivot = to_bullet(Eigen::Vector3d(offset_a.translation()));
      const btVector3 pivot_to_com = to_bullet(Eigen::Vector3d(-offset_b.translation()));
      if (l.joint_type == JointType::revolute) {
        body->setupRevolute(k - 1, l.mass, to_bullet(com[k].inertia), p - 1, rot_parent_to_this,
                            to_bullet(Eigen::Vector3d(offset_b.linear() * l.axis)), parent_com_to_pivot,
                            pivot_to_com, true);
      } else {
        body->setupFixed(k - 1, l.mass, to_bullet(com[k].inertia), p - 1, rot_parent_to_this,
                         parent_com_to_pivot, pivot_to_com);
      }
    }
    body->finalizeMultiDof();
    body->setLinearDamping(0);
    body->setAngularDamping(0);
    body->setMaxCoordinateVelocity(config.max_coordinate_velocity);
    body->setHasSelfCollision(config.self_collision);
    body->setCanSleep(false);

    X_com_base = com[0].X_link_com.inverse();
    Eigen::Isometry3d X_world_base = Eigen::Isometry3d::Identity();
    X_world_base.translation() = config.init_position;
    body->setBaseWorldTransform(to_bullet(Eigen::Isometry3d(X_world_base * com[0].X_link_com)));

    for (int i = 0; i < 12; ++i) motor_mb[i] = model.motor_links[i] - 1;
    for (int f = 0; f < 4; ++f) {
      const ModelLink& carrier = model.links[model.foot_links[f]];
      foot_mb[f] = model.foot_links[f] - 1;
      foot_child[f] = model.foot_shapes[f];
      p_com_foot[f] = com[model.foot_links[f]].X_link_com.inverse() *
                      carrier.shapes[model.foot_shapes[f]].X_link_shape.translation();
    }
    for (int leg = 0; leg < 4; ++leg)
      for (int j = 0; j < 3; ++j) body->setJointPos(motor_mb[leg * 3 + j], config.init_leg_q[j]);

    world.addMultiBody(body.get());
    add_colliders();
    add_joint_limits();
  }

  // Each link's shapes as one compound collider, self-collision pairs pruned by the model's analysis.
  void add_colliders() {
    const int n = static_cast<int>(model.links.size());

    // The model's analysis of this layout; none: every pair but parent and child is tested.
    const SelfCollisionPairs* self_pairs =
        config.self_collision && config.prune_self_collision && model.self_collision
            ? model.self_collision->find(model)
            : nullptr;
    for (int k = 0; k < n; ++k) {
      const ModelLink& l = model.links[k];
      if (l.shapes.empty()) continue;
      auto compound = std::make_unique<btCompoundShape>();
      compound->setMargin(kUrdfMargin);
      for (const CollisionShape& s : l.shapes) {
        btCollisionShape* child = own(detail::make_bullet_shape(s));
        compound->addChildShape(to_bullet(Eigen::Isometry3d(com[k].X_link_com.inverse() * s.X_link_shape)),
                                child);
      }
      btCollisionShape* shape = own(std::move(compound));
      auto col = std::make_unique<PrunedLinkCollider>(body.get(), k - 1, self_pairs);
      col->setCollisionShape(shape);
      col->setFriction(config.robot_friction);
      col->setRestitution(0);
      if (k == 0)
        body->setBaseCollider(col.get());
      else
        body->getLink(k - 1).m_collider = col.get();
      colliders.push_back(std::move(col));
    }
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
    for (auto& c : colliders)
      world.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }

  // The joints' limits, grouped into one constraint where Bullet's row order allows.
  void add_joint_limits() {
    const int n = static_cast<int>(model.links.size());
    // Grouping keeps Bullet's row order only while every limit is in the robot's island, i.e. every limited
    // link has a collider (a limit on a link without one has no island, and the world's sort would move it).
    bool every_limited_link_collides = true;
    std::vector<btMultiBodyConstraint*> each;
    for (int k = 1; k < n; ++k) {
      const ModelLink& l = model.links[k];
      if (l.joint_type != JointType::revolute || !(l.lower <= l.upper)) continue;
      limits.push_back(
          std::make_unique<btMultiBodyJointLimitConstraint>(body.get(), k - 1, l.lower, l.upper));
      each.push_back(limits.back().get());
      every_limited_link_collides = every_limited_link_collides && !l.shapes.empty();
    }
    if (config.group_joint_limits && every_limited_link_collides && !each.empty()) {
      joint_limits = std::make_unique<JointLimits>(body.get(), std::move(each));
      entered = {joint_limits.get()};
    } else {
      entered = std::move(each);
    }
    for (btMultiBodyConstraint* c : entered) world.addMultiBodyConstraint(c);
  }

  void read_state() {
    SimState& s = state;
    for (int i = 0; i < 12; ++i) {
      s.q[i] = body->getJointPos(motor_mb[i]);
      s.qd[i] = body->getJointVel(motor_mb[i]);
    }
    // btMultiBody's getter is world -> base; the base orientation is its inverse.
    const btQuaternion q_wb = body->getWorldToBaseRot().inverse();
    const Eigen::Quaterniond quat_world_com(q_wb.w(), q_wb.x(), q_wb.y(), q_wb.z());
    const Eigen::Matrix3d R_world_com = quat_world_com.toRotationMatrix();
    const Eigen::Vector3d p_world_com = to_eigen(body->getBasePos());
    s.R_world_base = R_world_com * X_com_base.linear();
    s.quat_world_base = Eigen::Quaterniond(s.R_world_base);
    s.p_world_base = p_world_com + R_world_com * X_com_base.translation();
    s.omega_world = to_eigen(body->getBaseOmega());
    s.v_world = to_eigen(body->getBaseVel()) + s.omega_world.cross(s.p_world_base - p_world_com);
    s.v_base = s.R_world_base.transpose() * s.v_world;
    s.omega_base = s.R_world_base.transpose() * s.omega_world;
    s.rpy = roll_pitch_yaw(s.quat_world_base);

    for (int f = 0; f < 4; ++f) {
      const btMultiBodyLinkCollider* col = body->getLink(foot_mb[f]).m_collider;
      s.feet[f].p_world = to_eigen(col->getWorldTransform() * to_bullet(p_com_foot[f]));
      s.feet[f].contact = false;
      s.feet[f].normal_force = 0.0;
      s.feet[f].force_world.setZero();
    }
    const int manifolds = dispatcher.getNumManifolds();
    for (int i = 0; i < manifolds; ++i) {
      const btPersistentManifold* m = dispatcher.getManifoldByIndexInternal(i);
      const int points = m->getNumContacts();
      if (points == 0) continue;
      const auto* a = btMultiBodyLinkCollider::upcast(m->getBody0());
      const auto* b = btMultiBodyLinkCollider::upcast(m->getBody1());
      const btMultiBodyLinkCollider* robot = a ? a : b;
      if ((a != nullptr) == (b != nullptr))
        continue;  // robot-robot or static-static: not a foot-ground contact
      for (int f = 0; f < 4; ++f) {
        if (robot->m_link != foot_mb[f]) continue;
        for (int j = 0; j < points; ++j) {
          const btManifoldPoint& pt = m->getContactPoint(j);
          // Which child of the link's compound touched: the foot sphere, or (merged links) the calf box.
          if ((a ? pt.m_index0 : pt.m_index1) != foot_child[f]) continue;
          s.feet[f].contact = true;
          s.feet[f].normal_force += pt.getAppliedImpulse() / config.dt;
          // The solver pushes body 0 along +normalWorldOnB (normal and friction alike), body 1 the other way.
          const btVector3 impulse = pt.m_normalWorldOnB * pt.getAppliedImpulse() +
                                    pt.m_lateralFrictionDir1 * pt.m_appliedImpulseLateral1 +
                                    pt.m_lateralFrictionDir2 * pt.m_appliedImpulseLateral2;
          s.feet[f].force_world += (a ? 1.0 : -1.0) * to_eigen(impulse) / config.dt;
        }
      }
    }
  }

  std::unique_ptr<BulletSnapshot> take_snapshot() const {
    auto s = std::make_unique<BulletSnapshot>();
    s->state = state;
    s->base_pos = body->getBasePos();
    s->base_vel = body->getBaseVel();
    s->base_omega = body->getBaseOmega();
    s->world_to_base = body->getWorldToBaseRot();
    for (int i = 0; i < body->getNumLinks(); ++i) {
      const bool moving = body->getLink(i).m_dofCount == 1;
      s->joint_pos.push_back(moving ? body->getJointPos(i) : 0.0);
      s->joint_vel.push_back(moving ? body->getJointVel(i) : 0.0);
    }
    return s;
  }

  // Every collision object leaves the world (their pairs and contact manifolds with them), the broadphase
  // resets its counters, and they come back in the order they were built in.
  void rebuild_collision_state() {
    for (auto& c : colliders) world.removeCollisionObject(c.get());
    for (auto& s : statics) world.removeCollisionObject(s.get());
    broadphase.resetPool(&dispatcher);
    for (auto& s : statics)
      world.addCollisionObject(s.get(), btBroadphaseProxy::StaticFilter,
                               btBroadphaseProxy::AllFilter ^ btBroadphaseProxy::StaticFilter);
    for (auto& c : colliders)
      world.addCollisionObject(c.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
  }

  void restore(const BulletSnapshot& s) {
    body->clearForcesAndTorques();
    body->setBasePos(s.base_pos);
    body->setBaseVel(s.base_vel);
    body->setBaseOmega(s.base_omega);
    body->setWorldToBaseRot(s.world_to_base);
    for (int i = 0; i < body->getNumLinks(); ++i) {
      if (body->getLink(i).m_dofCount != 1) continue;
      body->setJointPos(i, s.joint_pos[static_cast<std::size_t>(i)]);
      body->setJointVel(i, s.joint_vel[static_cast<std::size_t>(i)]);
    }
    body->forwardKinematics(scratch_q, scratch_m);
    body->updateCollisionObjectWorldTransforms(scratch_q, scratch_m);
    rebuild_collision_state();
    state = s.state;
    last_iterations = -1;
    base_force.setZero();
  }

  // tau finite and clipped (PhysicsWorld::step).
  void advance(const JointVector& tau) {
    for (int i = 0; i < 12; ++i) {
      state.tau[i] = tau[i];
      body->addJointTorque(motor_mb[i], tau[i]);
    }
    if (!base_force.isZero()) body->addBaseForce(btVector3(base_force.x(), base_force.y(), base_force.z()));
    world.stepSimulation(config.dt, 0);
    if (config.count_solver_iterations) {
      world.getAnalyticsData(analytics);
      last_iterations = 0;
      for (int i = 0; i < analytics.size(); ++i)
        last_iterations = std::max(last_iterations, analytics[i].m_numIterationsUsed);
    }
    state.t += config.dt;
    read_state();
  }
};

BulletWorld::BulletWorld(const A1Model& model, const WorldConfig& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
BulletWorld::~BulletWorld() = default;

void BulletWorld::advance(const JointVector& tau) {
  impl_->advance(tau);
}
void BulletWorld::set_base_force(const Eigen::Vector3d& force_world) {
  impl_->base_force = force_world;
}
const SimState& BulletWorld::state() const {
  return impl_->state;
}
const WorldConfig& BulletWorld::config() const {
  return impl_->config;
}
int BulletWorld::last_solver_iterations() const {
  return impl_->last_iterations;
}
double BulletWorld::robot_mass() const {
  return impl_->model.total_mass();
}
void BulletWorld::set_time(double t) {
  impl_->state.t = t;
}

std::unique_ptr<WorldSnapshot> BulletWorld::snapshot() const {
  return impl_->take_snapshot();
}

void BulletWorld::restore(const WorldSnapshot& snapshot) {
  const auto* s = dynamic_cast<const BulletSnapshot*>(&snapshot);
  if (!s) throw ModelError("restore: the snapshot is not of a Bullet world");
  if (s->joint_pos.size() != static_cast<std::size_t>(impl_->body->getNumLinks()))
    throw ModelError("restore: the snapshot is of a world with another link layout");
  impl_->restore(*s);
}

void BulletWorld::reset() {
  impl_->restore(*impl_->initial);
}

PhysicsInfo BulletWorld::info() const {
  const WorldConfig& c = impl_->config;
  PhysicsInfo i;
  i.backend = "bullet";
  i.engine = "Bullet btMultiBody, double precision";
  i.version = std::to_string(btGetVersion() / 100) + "." + std::to_string(btGetVersion() % 100);
  i.settings = {{"dt", c.dt},
                {"gravity", c.gravity},
                {"solver_iterations", c.solver.iterations},
                {"erp2", c.solver.erp2},
                {"friction_erp", c.solver.friction_erp},
                {"warmstarting_factor", c.solver.warmstarting_factor},
                {"residual_threshold", c.solver.residual_threshold},
                {"linear_slop", c.solver.linear_slop},
                {"robot_friction", c.robot_friction},
                {"ground_friction", c.ground_friction},
                {"torque_limit", c.torque_limit},
                {"self_collision", c.self_collision ? 1.0 : 0.0},
                {"merge_fixed_links", c.merge_fixed_links ? 1.0 : 0.0}};
  return i;
}

}  // namespace gaitsweep::sim
