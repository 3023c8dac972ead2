#include "gaits/field.hpp"

#include <gtest/gtest.h>

#include "gaits/gait_params.hpp"

namespace gaitsweep::gaits {
namespace {

struct Config {
  double gain = 1.0;
  int steps = 10;
  bool on = false;
};

const FieldTable<Config, double>& table() {
  static const FieldTable<Config, double> t = {
      {.key = "gain",
       .unit = "N/m",
       .min = 0,
       .max = 5,
       .get = read_member<&Config::gain>,
       .set = write_member<&Config::gain>},
      {.key = "steps",
       .kind = FieldKind::whole,
       .min = 1,
       .max = 100,
       .get = read_member<&Config::steps>,
       .set = write_member<&Config::steps>},
      {.key = "on",
       .kind = FieldKind::flag,
       .get = [](const Config& c) { return c.on ? 1.0 : 0.0; },
       .set = [](Config& c, double v) { c.on = v == 1.0; }},
  };
  return t;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

TEST(Field, MemberAccessorsReadAndWriteTheTypedMember) {
  Config c;
  set_field("cfg", table(), c, "steps", 42);
  set_field("cfg", table(), c, "gain", 2.5);
  set_field("cfg", table(), c, "on", 1);
  EXPECT_EQ(c.steps, 42);
  EXPECT_EQ(c.gain, 2.5);
  EXPECT_TRUE(c.on);
  EXPECT_EQ(find_field(table(), "steps")->get(c), 42.0);
}

TEST(Field, EveryRefusalNamesTheOwnerFieldValueAndWhatIsAccepted) {
  Config c;
  EXPECT_EQ(error_of([&] { set_field("cfg", table(), c, "gain", 6); }),
            "cfg: gain = 6 is out of range; expected 0 <= gain <= 5 [N/m]");
  EXPECT_EQ(error_of([&] { set_field("cfg", table(), c, "steps", 2.5); }),
            "cfg: steps = 2.5 is out of range; expected 1 <= steps <= 100, a whole number");
  EXPECT_EQ(error_of([&] { set_field("cfg", table(), c, "on", 2); }),
            "cfg: on = 2 is not accepted; expected 0 (false) or 1 (true)");
  EXPECT_EQ(error_of([&] { set_field("cfg", table(), c, "gian", 1); }),
            "cfg: 'gian' is unknown; accepted: gain, steps, on");
  EXPECT_EQ(c.gain, 1.0);  // nothing was set by a refused value
  EXPECT_EQ(c.steps, 10);
}

TEST(Field, NotANumberIsOutOfEveryRange) {
  Config c;
  c.gain = std::nan("");
  EXPECT_NE(error_of([&] { validate_fields("cfg", table(), c); }).find("cfg: gain = nan is out of range"),
            std::string::npos);
  c.gain = 1;
  EXPECT_EQ(error_of([&] { validate_fields("cfg", table(), c); }), "");
}

TEST(Field, TheGaitParametersAreATableOfTheTemplate) {
  // The unknown-name error lists the table's own keys, in its order.
  EXPECT_EQ(error_of([] { (void)param_info("step_length"); }),
            "parameter 'step_length' is unknown; accepted: " + field_keys(param_table()));
  EXPECT_EQ(field_keys(param_table())
                .rfind("omega_swing, omega_stance, sigma, mu, alpha, w, d_step, h, g_c, g_p", 0),
            0u);
  GaitParams p;
  EXPECT_EQ(error_of([&] { set_param(p, "g_c", -0.02); }),
            "g_c = -0.02 is out of range; expected 0 <= g_c <= 0.15 [m]");
}

}  // namespace
}  // namespace gaitsweep::gaits
