#include "sim/a1_model.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "sim/model_error.hpp"

namespace gaitsweep::sim {
namespace {

std::string shipped_urdf() {
  return std::string(embedded_a1_urdf());
}

TEST(A1Model, TotalMassIsTheFactSheetSum) {
  const A1Model m = default_a1_model();
  EXPECT_NEAR(m.total_mass(), 12.45401, 1e-6);
  EXPECT_EQ(m.links.size(), 19u);
}

TEST(A1Model, LinksFollowPyBulletDepthFirstFileOrder) {
  const A1Model m = default_a1_model();
  // PyBullet link index i is links[i + 1]; fact sheet §1.1.
  EXPECT_EQ(m.links[0].name, "base");
  EXPECT_EQ(m.links[1].name, "trunk");
  EXPECT_EQ(m.links[2].name, "imu_link");
  EXPECT_EQ(m.links[3].name, "FR_hip");
  EXPECT_EQ(m.links[7].name, "FL_hip");
  EXPECT_EQ(m.links[11].name, "RR_hip");
  EXPECT_EQ(m.links[15].name, "RL_hip");
  const std::array<int, 4> feet = {6, 10, 14, 18};
  EXPECT_EQ(m.foot_links, feet);
  EXPECT_EQ(m.motor_links[0], 3);
  EXPECT_EQ(m.motor_links[11], 17);
}

TEST(A1Model, PyBulletInertiaIsTheFactSheetTable) {
  const A1Model m = default_a1_model(InertiaMode::pybullet);
  struct Row {
    const char* link;
    double ixx, iyy, izz;
  };
  // Fact sheet §1.3 table.
  const Row rows[] = {
      {"trunk", 2.0373e-02, 3.3705e-02, 4.3508e-02},    {"FR_hip", 6.7976e-04, 1.11406e-03, 6.7976e-04},
      {"RL_thigh", 3.5038e-03, 3.5539e-03, 1.6869e-04}, {"FL_calf", 5.6894e-04, 5.6894e-04, 8.964e-06},
      {"RR_foot", 9.6e-06, 9.6e-06, 9.6e-06},             // a lone sphere at the COM: 2/5 m r^2
      {"imu_link", 1.6667e-10, 1.6667e-10, 1.6667e-10}};  // a lone 1 mm box: m (2 l^2) / 12
  for (const Row& r : rows) {
    const ModelLink& l = m.links[m.link_index(r.link)];
    EXPECT_NEAR(l.I_com(0, 0) / r.ixx, 1.0, 1e-4) << r.link;
    EXPECT_NEAR(l.I_com(1, 1) / r.iyy, 1.0, 1e-4) << r.link;
    EXPECT_NEAR(l.I_com(2, 2) / r.izz, 1.0, 1e-4) << r.link;
    EXPECT_EQ(l.I_com(0, 1), 0.0);
  }
}

// 0.1's rule: the AABB box for every link, the foot included (a 42 mm cube: 2 r + 2 margins).
TEST(A1Model, AabbInertiaBoxesEveryLinkAsGaitsweep01Did) {
  const A1Model m = default_a1_model(InertiaMode::aabb);
  const ModelLink& foot = m.links[m.link_index("FL_foot")];
  EXPECT_NEAR(foot.I_com(0, 0), 0.06 / 12 * 2 * 0.042 * 0.042, 1e-12);
  EXPECT_NEAR(foot.I_com(0, 0) / 1.764e-05, 1.0, 1e-9);
  const ModelLink& trunk = m.links[m.link_index("trunk")];
  EXPECT_EQ(trunk.I_com, default_a1_model(InertiaMode::pybullet).links[m.link_index("trunk")].I_com);
}

// The rule holds for any URDF, not as a special case of the A1's feet: a lone shape only keeps its own
// inertia when it sits exactly at the COM, unrotated.
TEST(A1Model, PyBulletInertiaRuleOnAMadeUpUrdf) {
  std::string urdf(embedded_a1_urdf());
  auto replace = [&](const std::string& from, const std::string& to, std::size_t after = 0) {
    const std::size_t at = urdf.find(from, after);
    ASSERT_NE(at, std::string::npos) << from;
    urdf.replace(at, from.size(), to);
  };
  // FR_foot: the sphere 1 mm off the COM -> the compound's AABB box (the cube above, shifted, same size).
  const std::size_t fr = urdf.find("<link name=\"FR_foot\">");
  replace("<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><sphere",
          "<origin xyz=\"0 0 0.001\" rpy=\"0 0 0\"/>\n      <geometry><sphere", fr);
  // FL_foot: at the COM but rotated -> the AABB box too (a rotation is not the identity transform).
  const std::size_t fl = urdf.find("<link name=\"FL_foot\">");
  replace("<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>\n      <geometry><sphere",
          "<origin xyz=\"0 0 0\" rpy=\"0.3 0 0\"/>\n      <geometry><sphere", fl);
  const A1Model m = parse_a1_model(urdf, InertiaMode::pybullet);
  const double box = 0.06 / 12 * 2 * 0.042 * 0.042, sphere = 0.4 * 0.06 * 0.02 * 0.02;
  EXPECT_NEAR(m.links[m.link_index("FR_foot")].I_com(2, 2), box, 1e-12);
  EXPECT_GT(m.links[m.link_index("FL_foot")].I_com(0, 0), 1.5 * sphere);
  EXPECT_NEAR(m.links[m.link_index("RR_foot")].I_com(1, 1), sphere, 1e-15);  // untouched: the sphere's own
  EXPECT_NEAR(m.links[m.link_index("RL_foot")].I_com(0, 0), 9.6e-6, 1e-15);
}

TEST(A1Model, UrdfInertiaKeepsTheFileTensor) {
  const A1Model m = default_a1_model(InertiaMode::urdf);
  const ModelLink& trunk = m.links[m.trunk_link];
  EXPECT_DOUBLE_EQ(trunk.I_com(0, 0), 0.01683993);
  EXPECT_DOUBLE_EQ(trunk.I_com(0, 2), 0.000597679);
  EXPECT_DOUBLE_EQ(trunk.I_com(2, 2), 0.064713601);
}

TEST(A1Model, JointFramesAndLimitsMatchTheFactSheet) {
  const A1Model m = default_a1_model();
  const ModelLink& fr_hip = m.links[m.link_index("FR_hip")];
  EXPECT_EQ(fr_hip.joint_name, "FR_hip_joint");
  EXPECT_TRUE(fr_hip.X_parent_joint.translation().isApprox(Eigen::Vector3d(0.183, -0.047, 0)));
  EXPECT_NEAR(fr_hip.upper, 0.802851455917, 1e-12);
  const ModelLink& rl_thigh = m.links[m.link_index("RL_thigh")];
  EXPECT_TRUE(rl_thigh.X_parent_joint.translation().isApprox(Eigen::Vector3d(0, 0.0838, 0)));
  EXPECT_TRUE(rl_thigh.axis.isApprox(Eigen::Vector3d::UnitY()));
  const ModelLink& calf = m.links[m.link_index("FL_calf")];
  EXPECT_NEAR(calf.lower, -2.69653369433, 1e-12);
  EXPECT_NEAR(calf.upper, -0.916297857297, 1e-12);
}

// The project's model is written from the fact sheet; where the original course file is available, every
// mass, COM, inertia tensor, joint origin, axis and limit must agree with it.
TEST(A1Model, AgreesWithTheOriginalCourseFile) {
  const std::filesystem::path original =
      std::filesystem::path(GAITSWEEP_SHARED_DIR) / "reference" / "a1.urdf";
  if (!std::filesystem::exists(original)) GTEST_SKIP() << "reference URDF not present (user clone)";
  for (InertiaMode mode : {InertiaMode::urdf, InertiaMode::pybullet, InertiaMode::aabb}) {
    const A1Model ours = default_a1_model(mode);
    const A1Model theirs = load_a1_model(original, mode);
    ASSERT_EQ(ours.links.size(), theirs.links.size());
    for (std::size_t i = 0; i < ours.links.size(); ++i) {
      const ModelLink& a = ours.links[i];
      const ModelLink& b = theirs.links[i];
      EXPECT_EQ(a.name, b.name);
      EXPECT_EQ(a.parent, b.parent);
      EXPECT_NEAR(a.mass, b.mass, 1e-12) << a.name;
      EXPECT_TRUE(a.p_link_com.isApprox(b.p_link_com, 1e-9) || (a.p_link_com - b.p_link_com).norm() < 1e-12)
          << a.name;
      EXPECT_LT((a.I_com - b.I_com).norm(), 1e-12) << a.name;
      EXPECT_LT((a.X_parent_joint.matrix() - b.X_parent_joint.matrix()).norm(), 1e-12) << a.name;
      EXPECT_TRUE(a.axis.isApprox(b.axis)) << a.name;
      EXPECT_NEAR(a.lower, b.lower, 1e-12) << a.name;
      EXPECT_NEAR(a.upper, b.upper, 1e-12) << a.name;
      ASSERT_EQ(a.shapes.size(), b.shapes.size()) << a.name;
      for (std::size_t s = 0; s < a.shapes.size(); ++s) {
        EXPECT_EQ(a.shapes[s].kind, b.shapes[s].kind) << a.name;
        EXPECT_LT((a.shapes[s].size - b.shapes[s].size).norm(), 1e-12) << a.name;
        EXPECT_LT((a.shapes[s].X_link_shape.matrix() - b.shapes[s].X_link_shape.matrix()).norm(), 1e-9)
            << a.name;
      }
    }
  }
}

TEST(A1Model, PayloadAddsMassAndMovesTheTrunkCom) {
  const A1Model m = default_a1_model();
  const A1Model loaded = with_payload(m, Payload{2.0, Eigen::Vector3d(0.1, 0, 0)});
  EXPECT_NEAR(loaded.total_mass(), m.total_mass() + 2.0, 1e-12);
  const ModelLink& t0 = m.links[m.trunk_link];
  const ModelLink& t1 = loaded.links[loaded.trunk_link];
  EXPECT_NEAR(t1.p_link_com.x(), (t0.mass * t0.p_link_com.x() + 2.0 * 0.1) / (t0.mass + 2.0), 1e-12);
  EXPECT_GT(t1.I_com(1, 1), t0.I_com(1, 1));  // a mass off the y axis adds pitch inertia
  EXPECT_THROW((void)with_payload(m, Payload{-1.0, Eigen::Vector3d::Zero()}), ModelError);
}

std::string error_of(const std::string& urdf) {
  try {
    (void)parse_a1_model(urdf);
  } catch (const ModelError& e) {
    return e.what();
  }
  return "";
}

TEST(A1Model, MissingFileNamesThePath) {
  try {
    (void)load_a1_model("/nonexistent/robot.urdf");
    FAIL() << "expected ModelError";
  } catch (const ModelError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/robot.urdf"), std::string::npos);
  }
}

TEST(A1Model, MalformedXmlIsRefused) {
  const std::string text = shipped_urdf().substr(0, 2000);  // cut mid-document
  EXPECT_NE(error_of(text).find("is not well-formed XML"), std::string::npos) << error_of(text);
}

TEST(A1Model, UnknownJointNameIsNamed) {
  const std::string text =
      std::regex_replace(shipped_urdf(), std::regex("\"FR_hip_joint\""), "\"FR_hip_pivot\"");
  EXPECT_NE(error_of(text).find("FR_hip_joint"), std::string::npos) << error_of(text);
}

TEST(A1Model, NegativeMassIsNamed) {
  const std::string text =
      std::regex_replace(shipped_urdf(), std::regex("<mass value=\"1.013\"/>"), "<mass value=\"-1.013\"/>",
                         std::regex_constants::format_first_only);
  const std::string err = error_of(text);
  EXPECT_NE(err.find("FR_thigh"), std::string::npos) << err;
  EXPECT_NE(err.find("mass"), std::string::npos) << err;
}

}  // namespace
}  // namespace gaitsweep::sim

namespace gaitsweep::sim {
namespace {

TEST(A1Model, MergingFixedLinksKeepsMassAndCentreOfMass) {
  const A1Model m = default_a1_model();
  const A1Model merged = merge_fixed_links(m);
  EXPECT_EQ(merged.links.size(), 13u);  // root (base + trunk + imu) and 4 x (hip, thigh, calf + foot)
  EXPECT_NEAR(merged.total_mass(), m.total_mass(), 1e-12);
  for (const ModelLink& l : merged.links)
    EXPECT_TRUE(l.parent < 0 || l.joint_type == JointType::revolute) << l.name;
  const ModelLink& calf = merged.links[merged.foot_links[0]];
  EXPECT_EQ(calf.name, "FR_calf");
  EXPECT_NEAR(calf.mass, 0.166 + 0.06, 1e-12);
  const CollisionShape& foot = calf.shapes[merged.foot_shapes[0]];
  EXPECT_EQ(foot.kind, CollisionShape::Kind::sphere);
  EXPECT_EQ(foot.source_link, "FR_foot");
  EXPECT_TRUE(foot.X_link_shape.translation().isApprox(Eigen::Vector3d(0, 0, -0.2)));
  // The merged calf's COM is the mass-weighted mean of calf and foot.
  const Eigen::Vector3d expected =
      (0.166 * Eigen::Vector3d(0.006435, 0, -0.107388) + 0.06 * Eigen::Vector3d(0, 0, -0.2)) / 0.226;
  EXPECT_TRUE(calf.p_link_com.isApprox(expected, 1e-12));
  EXPECT_EQ(merged.motor_links[0], merged.link_index("FR_hip"));
}

}  // namespace
}  // namespace gaitsweep::sim

namespace gaitsweep::sim {
namespace {

// Issue 14, class 6: a broken number or reference in a URDF is named (link or joint, field, value), in every
// inertia mode; nothing runs with a value urdfdom silently replaced.
TEST(A1Model, BrokenValuesAreNamedByLinkFieldAndValue) {
  const std::string good(embedded_a1_urdf());
  struct Case {
    std::string from, to, expect;
  };
  const Case cases[] = {
      {"<mass value=\"0.06\"/>", "<mass value=\"nan\"/>", "link 'FR_foot' mass value = \"nan\""},
      {"<mass value=\"0.06\"/>", "<mass value=\"1e400\"/>", "link 'FR_foot' mass value = \"1e400\""},
      {"<mass value=\"0.06\"/>", "<mass value=\"0.06kg\"/>", "\"0.06kg\" is not a list of finite numbers"},
      {"<mass value=\"0.06\"/>", "<mass value=\"-0.06\"/>", "link 'FR_foot' has mass -0.06"},
      {"<inertia ixx=\"9.6e-06\"", "<inertia ixx=\"-1\"", "link 'FR_foot' inertia ixx = -1 is negative"},
      {"<sphere radius=\"0.02\"/>", "<sphere radius=\"-0.02\"/>",
       "link 'FR_foot' collision sphere radius must be > 0"},
      {"<child link=\"FR_foot\"/>", "<child link=\"FR_toe\"/>",
       "joint 'FR_foot_fixed' names child link 'FR_toe'"},
      // Not a tree (a fuzzer's find: urdfdom keeps a loop's links alive for ever).
      {"<child link=\"FR_foot\"/>", "<child link=\"FR_calf\"/>",
       "joint 'FR_foot_fixed' joins link 'FR_calf' to itself"},
      {"<child link=\"FR_foot\"/>", "<child link=\"trunk\"/>",
       "joint 'FR_foot_fixed' gives link 'trunk' a second parent (joint 'floating_base' gives it one)"},
      {"<parent link=\"base\"/>", "<parent link=\"FR_foot\"/>", "closes a loop through link"},
  };
  for (const Case& c : cases) {
    std::string urdf = good;
    const std::size_t at = urdf.find(c.from);
    ASSERT_NE(at, std::string::npos) << c.from;
    urdf.replace(at, c.from.size(), c.to);
    for (InertiaMode mode : {InertiaMode::pybullet, InertiaMode::urdf, InertiaMode::aabb}) {
      try {
        (void)parse_a1_model(urdf, mode);
        ADD_FAILURE() << "accepted: " << c.to;
      } catch (const ModelError& e) {
        EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
      }
    }
  }
}

// A fuzzer's find: TinyXML reads past the end of a text that stops inside a multi-byte character. Text that
// is not UTF-8 is refused with where it stops being text, before any XML parser sees it.
TEST(A1Model, TextThatIsNotUtf8IsRefusedWithItsOffset) {
  const std::string good(embedded_a1_urdf());
  const std::string line = std::to_string(1 + std::count(good.begin(), good.end(), '\n'));
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {good + "\xF2\xF2",
       "byte " + std::to_string(good.size()) + " (line " + line + ") is no part of a UTF-8"},
      {good + std::string(1, '\0'), "byte " + std::to_string(good.size()) + " (line " + line + ") is a NUL"},
      {"<robot>\xC3(</robot>", "byte 7 (line 1) is no part of a UTF-8 character"},
  };
  for (const Case& c : cases) try {
      (void)parse_a1_model(c.text, InertiaMode::pybullet);
      ADD_FAILURE() << "accepted: " << c.expect;
    } catch (const ModelError& e) {
      EXPECT_NE(std::string(e.what()).find(c.expect), std::string::npos) << e.what();
    }
  // Multi-byte characters that are whole are text: a comment in another script still parses.
  std::string with_comment = good;
  with_comment.insert(with_comment.find("<robot"), "<!-- Gelände, 四足 -->\n");
  EXPECT_EQ(parse_a1_model(with_comment, InertiaMode::pybullet).links.size(),
            parse_a1_model(good, InertiaMode::pybullet).links.size());
}

}  // namespace
}  // namespace gaitsweep::sim
