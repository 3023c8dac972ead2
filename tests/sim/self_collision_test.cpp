#include "sim/self_collision.hpp"

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>
#include <regex>
#include <string>

#include <gtest/gtest.h>

#include "model_support.hpp"
#include "sim/bullet_world.hpp"

namespace gaitsweep::sim {
namespace {

using testing::model;

const SelfCollisionPairs& pairs() {
  static const SelfCollisionPairs p = analyse_self_collision(model());
  return p;
}

const LinkPairVerdict& verdict(const A1Model& m, const SelfCollisionPairs& p, const char* a, const char* b) {
  int ia = m.link_index(a), ib = m.link_index(b);
  if (ia > ib) std::swap(ia, ib);
  for (const LinkPairVerdict& v : p.pairs)
    if (v.a == ia && v.b == ib) return v;
  throw std::runtime_error(std::string("no pair ") + a + " - " + b);
}

std::vector<double> start_angles(const A1Model& m) {
  std::vector<double> q(m.links.size(), 0.0);
  for (int leg = 0; leg < 4; ++leg) {
    q[static_cast<std::size_t>(m.motor_links[3 * leg + 1])] = std::numbers::pi / 4;
    q[static_cast<std::size_t>(m.motor_links[3 * leg + 2])] = -std::numbers::pi / 2;
  }
  return q;
}

TEST(SelfCollision, EveryPairButParentAndChildIsJudged) {
  const SelfCollisionPairs& p = pairs();
  // 18 links with shapes (base has none): 153 pairs, of which 17 are parent and child.
  EXPECT_EQ(p.pairs.size(), 153u);
  EXPECT_EQ(p.count(PairVerdict::parent_child), 17);
  EXPECT_DOUBLE_EQ(p.contact_distance, 0.03);
  EXPECT_GE(p.count(PairVerdict::cannot_touch), 40);
  // A world skips exactly the pairs proven apart, whichever way round Bullet asks; parent and child are
  // Bullet's own rule, and the base (no shapes) is never judged.
  int skipped = 0;
  for (const LinkPairVerdict& v : p.pairs) {
    EXPECT_EQ(p.tests(v.a, v.b), v.verdict != PairVerdict::cannot_touch);
    EXPECT_EQ(p.tests(v.b, v.a), p.tests(v.a, v.b));
    skipped += p.tests(v.a, v.b) ? 0 : 1;
  }
  EXPECT_EQ(skipped, p.count(PairVerdict::cannot_touch));
  EXPECT_TRUE(p.tests(0, model().link_index("FR_foot")));
  EXPECT_TRUE(p.tests(5, 99));
}

// The knee folds the foot towards the thigh: at the calf's lower limit (widened by the analysis's 0.1 rad)
// the angle between thigh and calf is pi - 2.6965 - 0.1, the foot centre is 0.2 m down the calf, so it is
// 0.2 sin(0.345) = 0.0676 m from the thigh's axis; less the thigh box's half-thickness 0.017 and the foot's
// radius 0.02, 0.0306 m: just more than the contact distance of 0.03 m.
TEST(SelfCollision, AThighNeverTouchesItsOwnFootByHand) {
  const A1Model& m = model();
  const double fold = std::numbers::pi - 2.69653369433 - 0.1;
  const double by_hand = 0.2 * std::sin(fold) - 0.017 - 0.02;
  for (const char* leg : {"FR", "FL", "RR", "RL"}) {
    const std::string thigh = std::string(leg) + "_thigh", foot = std::string(leg) + "_foot";
    const LinkPairVerdict& v = verdict(m, pairs(), thigh.c_str(), foot.c_str());
    EXPECT_EQ(v.verdict, PairVerdict::cannot_touch) << leg;
    EXPECT_GT(v.distance, 0.03) << leg;            // proven clear of the contact distance
    EXPECT_LE(v.distance, by_hand + 1e-9) << leg;  // and a true lower bound: never above the real minimum
  }
  // Bullet's own distance in that pose (calf at its lower limit, hip and thigh anywhere) is the hand value
  // without the widening.
  std::vector<double> q = start_angles(m);
  q[static_cast<std::size_t>(m.link_index("FR_calf"))] = -2.69653369433;
  EXPECT_NEAR(link_distance(m, q, m.link_index("FR_thigh"), m.link_index("FR_foot")),
              0.2 * std::sin(std::numbers::pi - 2.69653369433) - 0.017 - 0.02, 1e-6);
}

// The front hips: each a cylinder (radius 0.046, length 0.04, as a 32-gon prism with a 0.001 margin) about
// the y axis, 0.047 m either side of the middle, turning about x. Straight, their faces are
// 2 (0.047 - 0.02 - 0.001) = 0.052 m apart; turned by 0.8 rad each reaches y = 0.047 - 0.02 cos 0.8 -
// 0.046 sin 0.8 = 0.00007 m from the middle, so with the margins they overlap: the pair can touch.
TEST(SelfCollision, TheTwoFrontHipsCanTouch) {
  const A1Model& m = model();
  EXPECT_EQ(verdict(m, pairs(), "FR_hip", "FL_hip").verdict, PairVerdict::can_touch);
  const int fr = m.link_index("FR_hip"), fl = m.link_index("FL_hip");
  std::vector<double> q = start_angles(m);
  EXPECT_NEAR(link_distance(m, q, fr, fl), 0.052, 1e-6);
  q[static_cast<std::size_t>(fr)] = -0.8;
  q[static_cast<std::size_t>(fl)] = 0.8;
  const double reach = 0.047 - 0.02 * std::cos(0.8) - 0.046 * std::sin(0.8);
  // A 32-gon's side lies up to 0.046 (1 - cos(pi/32)) = 0.0002 m inside its circle.
  EXPECT_NEAR(link_distance(m, q, fr, fl), 2 * (reach - 0.001), 5e-4);
}

// The proof must hold at every configuration in range: sample many and measure each pruned pair with
// Bullet's GJK. A wrong bound (a lever arm too short, a joint left out) shows up as a pair closer than
// its proven lower bound.
TEST(SelfCollision, NoSampledConfigurationBeatsAProvenBound) {
  const A1Model& m = model();
  std::mt19937_64 rng(7);
  std::vector<double> q(m.links.size(), 0.0);
  int checked = 0;
  for (int sample = 0; sample < 400; ++sample) {
    for (std::size_t k = 1; k < m.links.size(); ++k) {
      const ModelLink& l = m.links[k];
      if (l.joint_type != JointType::revolute) continue;
      // Mostly near the limits, where the links fold most.
      std::uniform_real_distribution<double> u(l.lower - 0.1, l.upper + 0.1);
      q[k] = u(rng);
      if (sample % 3 == 0) q[k] = (rng() % 2) ? l.lower - 0.1 : l.upper + 0.1;
    }
    for (const LinkPairVerdict& v : pairs().pairs) {
      if (v.verdict != PairVerdict::cannot_touch) continue;
      const double d = link_distance(m, q, v.a, v.b);
      ASSERT_GE(d, v.distance - 1e-9)
          << m.links[static_cast<std::size_t>(v.a)].name << " - "
          << m.links[static_cast<std::size_t>(v.b)].name << " at sample " << sample;
      ++checked;
    }
  }
  EXPECT_GT(checked, 15000);
}

// The analysis reads the joint ranges: let the knee fold all the way (a made-up limit) and the thigh can
// meet its foot; take the hip's range away and the front hips can no longer meet.
TEST(SelfCollision, AMadeUpModelGetsItsOwnVerdicts) {
  std::string urdf(embedded_a1_urdf());
  // FR_calf_joint: lower -2.6965 -> -3.1 (the foot folds onto the thigh).
  const std::string calf = "<limit lower=\"-2.69653369433\" upper=\"-0.916297857297\"";
  const std::size_t at = urdf.find(calf);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, calf.size(), "<limit lower=\"-3.1\" upper=\"-0.916297857297\"");
  // Both front hip joints locked to a 0.02 rad range about 0.
  urdf = std::regex_replace(urdf, std::regex("<limit lower=\"-0.802851455917\" upper=\"0.802851455917\""),
                            "<limit lower=\"-0.01\" upper=\"0.01\"");
  const A1Model m = parse_a1_model(urdf);
  const SelfCollisionPairs p = analyse_self_collision(m);
  EXPECT_EQ(verdict(m, p, "FR_thigh", "FR_foot").verdict, PairVerdict::can_touch);
  EXPECT_EQ(verdict(m, p, "FL_thigh", "FL_foot").verdict, PairVerdict::cannot_touch);
  EXPECT_EQ(verdict(m, p, "FR_hip", "FL_hip").verdict, PairVerdict::cannot_touch);
}

// A model loaded for simulation carries one analysis per layout, made when it was loaded; its copies share
// them, and a copy whose shapes or joint ranges were edited finds none (its worlds test every pair).
TEST(SelfCollision, ALoadedModelCarriesAnAnalysisOfEachLayout) {
  const A1Model& m = model();
  ASSERT_TRUE(m.self_collision);
  const SelfCollisionPairs* own = m.self_collision->find(m);
  ASSERT_NE(own, nullptr);
  EXPECT_EQ(own->links, 19);
  // The shipped model's analyses were made when gaitsweep was built (sim/embedded_self_collision.hpp): they
  // are exactly what the analysis finds now, verdicts, bounds and node counts, in both layouts.
  const auto same = [](const SelfCollisionPairs& x, const SelfCollisionPairs& y) {
    EXPECT_EQ(x.links, y.links);
    EXPECT_EQ(x.contact_distance, y.contact_distance);
    ASSERT_EQ(x.pairs.size(), y.pairs.size());
    for (std::size_t i = 0; i < x.pairs.size(); ++i) {
      EXPECT_EQ(x.pairs[i].a, y.pairs[i].a);
      EXPECT_EQ(x.pairs[i].b, y.pairs[i].b);
      EXPECT_EQ(x.pairs[i].verdict, y.pairs[i].verdict) << i;
      EXPECT_EQ(x.pairs[i].distance, y.pairs[i].distance) << i;
      EXPECT_EQ(x.pairs[i].nodes, y.pairs[i].nodes) << i;
    }
  };
  same(*own, pairs());
  const A1Model loaded = with_payload(m, Payload{3.0, Eigen::Vector3d(0.05, 0, 0)});
  EXPECT_EQ(loaded.self_collision->find(loaded), own);  // a payload moves no shape
  const A1Model merged = merge_fixed_links(loaded);
  const SelfCollisionPairs* merged_pairs = merged.self_collision->find(merged);
  ASSERT_NE(merged_pairs, nullptr);
  EXPECT_NE(merged_pairs, own);
  EXPECT_EQ(merged_pairs->links, 13);
  same(*merged_pairs, analyse_self_collision(merge_fixed_links(m)));
  A1Model changed = m;
  changed.links[static_cast<std::size_t>(m.link_index("FR_calf"))].lower = -3.1;
  EXPECT_EQ(changed.self_collision->find(changed), nullptr);
  EXPECT_FALSE(parse_a1_model(embedded_a1_urdf()).self_collision);  // a bare parse analyses nothing
}

// A file with the shipped geometry gets the analyses made at build time; a file with another joint range gets
// its own, made when it is loaded.
TEST(SelfCollision, AModelFileGetsTheAnalysesOfItsOwnGeometry) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "gaitsweep_self_collision_test";
  std::filesystem::create_directories(dir);
  std::string urdf(embedded_a1_urdf());
  { std::ofstream(dir / "same.urdf") << urdf; }
  const A1Model same = load_a1_model(dir / "same.urdf");
  ASSERT_TRUE(same.self_collision);
  EXPECT_EQ(same.self_collision->by_geometry().size(), model().self_collision->by_geometry().size());
  EXPECT_EQ(same.self_collision->find(same)->count(PairVerdict::cannot_touch),
            pairs().count(PairVerdict::cannot_touch));
  const std::string calf = "<limit lower=\"-2.69653369433\" upper=\"-0.916297857297\"";
  const std::size_t at = urdf.find(calf);
  ASSERT_NE(at, std::string::npos);
  urdf.replace(at, calf.size(), "<limit lower=\"-3.1\" upper=\"-0.916297857297\"");
  { std::ofstream(dir / "folded.urdf") << urdf; }
  const A1Model folded = load_a1_model(dir / "folded.urdf");
  ASSERT_TRUE(folded.self_collision);
  const SelfCollisionPairs* p = folded.self_collision->find(folded);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(verdict(folded, *p, "FR_thigh", "FR_foot").verdict, PairVerdict::can_touch);
  EXPECT_EQ(verdict(folded, *p, "FL_thigh", "FL_foot").verdict, PairVerdict::cannot_touch);
  EXPECT_EQ(model().self_collision->find(folded), nullptr);
  std::filesystem::remove_all(dir);
}

// The point of it all: the same physics, bit for bit. Flail every joint with large torques, so that the
// robot throws its legs about, falls and rolls, with every pair tested and with the pruned pairs skipped.
// Pruned: the loaded model, whose analyses skip every pair proven apart from the first step; not: a bare
// parse, without analyses, every pair tested.
std::vector<Eigen::Vector3d> flail(bool prune, bool merge) {
  const A1Model m = prune ? model() : parse_a1_model(embedded_a1_urdf());
  WorldConfig c;
  c.merge_fixed_links = merge;
  BulletWorld w(m, c);
  std::vector<Eigen::Vector3d> path;
  for (int i = 0; i < 3000; ++i) {
    JointVector tau;
    for (int j = 0; j < 12; ++j) tau[j] = 33.5 * std::sin(0.0037 * i * (j + 3) + j);
    if (w.step(tau)) break;
    path.push_back(w.state().p_world_base);
    path.push_back(w.state().omega_world);
  }
  return path;
}

TEST(SelfCollision, SkippingThePrunedPairsChangesNoBit) {
  for (bool merge : {false, true}) {
    const std::vector<Eigen::Vector3d> all = flail(false, merge);
    const std::vector<Eigen::Vector3d> pruned = flail(true, merge);
    // and the pruned world had pairs to skip: its layout's analysis proves some apart
    const A1Model layout = merge ? merge_fixed_links(model()) : model();
    ASSERT_NE(layout.self_collision->find(layout), nullptr);
    EXPECT_GE(layout.self_collision->find(layout)->count(PairVerdict::cannot_touch), 20) << merge;
    ASSERT_EQ(all.size(), pruned.size());
    ASSERT_EQ(all.size(), 6000u);
    EXPECT_EQ(std::memcmp(all.data(), pruned.data(), all.size() * sizeof(Eigen::Vector3d)), 0) << merge;
    // and the flailing did move the robot about
    EXPECT_GT((all.back() - all.front()).norm(), 0.0);
  }
}

}  // namespace
}  // namespace gaitsweep::sim
