// The robustness envelope: bisection on the 50 % fall rate, resumable, the same on any thread count.

#include "search/envelope.hpp"

#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "model_support.hpp"
#include "reports/envelope_report.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {

using testing::model;

// Trot pushed sideways at t = 2 s: 0 N s stands, 30 N s (2.4 m/s of a 12.5 kg trunk) knocks it over.
EnvelopeSpec push_spec() {
  EnvelopeSpec spec;
  spec.gaits = {"trot"};
  spec.vary = {Disturbance::push};
  spec.ranges = {{0.0, 30.0, "N s", "push.impulse"}};
  spec.replicates = 4;
  spec.grid = 3;
  spec.bisections = 2;
  spec.base.duration = 3.0;
  return spec;
}

TEST(Envelope, BisectionBracketsTheFiftyPercentPush) {
  const std::filesystem::path dir = testing::scratch_dir("envelope") / "push";
  std::filesystem::remove_all(dir);
  engine::Scheduler two(2);
  const EnvelopeResult r = run_envelope(push_spec(), model(), two, dir);
  ASSERT_EQ(r.cells.size(), 1u);
  const EnvelopeCell& c = r.cells[0];
  EXPECT_EQ(c.verdict, EnvelopeCell::Verdict::crossed);
  ASSERT_TRUE(c.bracket);
  EXPECT_DOUBLE_EQ(c.bracket->second - c.bracket->first, 15.0 / 4);  // the grid's step, halved twice
  EXPECT_EQ(c.levels.size(), 5u);
  EXPECT_EQ(r.runs_simulated, 5 * 4);
  // The bracket's ends are on their sides of 50 %.
  for (const LevelResult& l : c.levels) {
    if (l.level == c.bracket->first) {
      EXPECT_LT(l.fall_rate(), 0.5);
    }
    if (l.level == c.bracket->second) {
      EXPECT_GE(l.fall_rate(), 0.5);
    }
  }
  EXPECT_EQ(c.curve().front().falls, 0);  // unpushed, every run stands
  EXPECT_EQ(c.curve().back().falls, 4);   // 30 N s knocks every one over

  // Run again: nothing is simulated, and the answer is the same.
  const EnvelopeResult again = run_envelope(push_spec(), model(), two, dir);
  EXPECT_EQ(again.runs_simulated, 0);
  EXPECT_EQ(again.levels_resumed, 5);
  EXPECT_EQ(reports::envelope_csv(again.cells), reports::envelope_csv(r.cells));

  // One thread, a fresh folder: byte-identical.
  const std::filesystem::path one_dir = testing::scratch_dir("envelope") / "push_one_thread";
  std::filesystem::remove_all(one_dir);
  engine::Scheduler one(1);
  EXPECT_EQ(reports::envelope_csv(run_envelope(push_spec(), model(), one, one_dir).cells),
            reports::envelope_csv(r.cells));

  // Other settings in the same folder are refused, naming what differs.
  EnvelopeSpec other = push_spec();
  other.replicates = 8;
  try {
    (void)run_envelope(other, model(), two, dir);
    ADD_FAILURE() << "accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("replicates 4 (8)"), std::string::npos) << e.what();
  }
}

TEST(Envelope, AKilledEnvelopeResumesFromItsLog) {
  // A log cut after two levels, its last line torn: the rest runs, the result is the uninterrupted one's.
  const std::filesystem::path whole = testing::scratch_dir("envelope") / "whole";
  const std::filesystem::path cut = testing::scratch_dir("envelope") / "cut";
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(cut);
  engine::Scheduler two(2);
  const EnvelopeResult full = run_envelope(push_spec(), model(), two, whole);
  std::filesystem::create_directories(cut);
  std::filesystem::copy_file(whole / "envelope.json", cut / "envelope.json");
  const std::string log = testing::slurp(whole / "levels.jsonl");
  std::size_t second = log.find('\n', log.find('\n') + 1);
  {
    std::ofstream out(cut / "levels.jsonl", std::ios::binary);
    out << log.substr(0, second + 1) << log.substr(second + 1, 20);  // two lines and a torn third
  }
  const EnvelopeResult resumed = run_envelope(push_spec(), model(), two, cut);
  EXPECT_EQ(resumed.levels_resumed, 2);
  EXPECT_EQ(resumed.runs_simulated, 3 * 4);
  EXPECT_EQ(reports::envelope_csv(resumed.cells), reports::envelope_csv(full.cells));
}

// levels.jsonl is checked field by field on resume: an edited count (falls -3 once gave "holds to 16 kg
// (-75 %)"), a value of the wrong type, a level outside the range are each named by file and line, never
// counted, and their levels run again: the result is the unedited one's.
TEST(Envelope, EditedLevelsAreNamedAndRunAgain) {
  const std::filesystem::path whole = testing::scratch_dir("envelope") / "whole_for_edits";
  const std::filesystem::path edited = testing::scratch_dir("envelope") / "edited";
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(edited);
  engine::Scheduler two(2);
  const EnvelopeResult full = run_envelope(push_spec(), model(), two, whole);
  std::filesystem::create_directories(edited);
  std::filesystem::copy_file(whole / "envelope.json", edited / "envelope.json");
  std::istringstream lines(testing::slurp(whole / "levels.jsonl"));
  std::string out, line;
  for (int n = 1; std::getline(lines, line); ++n) {
    nlohmann::json j = nlohmann::json::parse(line);
    if (n == 1) j["falls"] = -3;
    if (n == 2) j["v_mean"] = "fast";
    if (n == 3) j["level"] = 1e300;
    out += j.dump() + "\n";
  }
  {
    std::ofstream f(edited / "levels.jsonl", std::ios::binary);
    f << out;
  }
  const EnvelopeResult resumed = run_envelope(push_spec(), model(), two, edited);
  ASSERT_EQ(resumed.rejected.size(), 3u);
  const std::string file = (edited / "levels.jsonl").string();
  EXPECT_EQ(resumed.rejected[0], file + ":1: falls = -3; accepted: a whole number from 0 to runs, 4");
  EXPECT_EQ(resumed.rejected[1], file + ":2: v_mean = \"fast\"; accepted: a speed in m/s, |v_mean| <= 100");
  EXPECT_EQ(resumed.rejected[2], file + ":3: level = 1e+300; accepted: a number from 0.0 to 30.0");
  EXPECT_EQ(resumed.runs_simulated, 3 * 4);
  EXPECT_EQ(reports::envelope_csv(resumed.cells), reports::envelope_csv(full.cells));
}

TEST(Envelope, ScenariosCarryTheDisturbanceAndTheirOwnSeeds) {
  engine::Scenario base;
  base.seed = 40;
  const engine::Scenario s = envelope_scenario(base, "bound", Disturbance::box_height, 0.1, 3);
  EXPECT_EQ(s.terrain, engine::TerrainKind::boxes);
  EXPECT_EQ(s.box_height, 0.1);
  EXPECT_EQ(s.seed, 43u);
  EXPECT_TRUE(s.stop_on_fall);
  EXPECT_EQ(s.params.phi, engine::preset_params("bound").phi);
  EXPECT_EQ(envelope_scenario(base, "trot", Disturbance::friction, 0.3, 0).ground_friction, 0.3);
  EXPECT_EQ(envelope_scenario(base, "trot", Disturbance::push, 12, 0).push.impulse, 12.0);
  EXPECT_EQ(envelope_scenario(base, "trot", Disturbance::payload, 5, 0).payload_mass, 5.0);
}

TEST(Envelope, BadSettingsAreRefusedNamingTheField) {
  auto error_of = [](const EnvelopeSpec& s) -> std::string {
    try {
      validate(s);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(error_of(push_spec()), "");
  EnvelopeSpec s = push_spec();
  s.replicates = 1;
  EXPECT_NE(error_of(s).find("--replicates = 1"), std::string::npos);
  s = push_spec();
  s.gaits = {"amble"};
  EXPECT_NE(error_of(s).find("preset 'amble' is unknown"), std::string::npos);
  s = push_spec();
  s.vary = {Disturbance::payload};
  s.ranges = {{0.0, 30.0, "kg", "payload"}};
  EXPECT_NE(error_of(s).find("payload = 30 is out of range"), std::string::npos);
  s = push_spec();
  s.base.schedule.segments.push_back({0.0, "trot", engine::preset_params("trot"), {}});
  EXPECT_NE(error_of(s).find("--base has a schedule"), std::string::npos);
  s = push_spec();
  s.grid = 1;
  EXPECT_NE(error_of(s).find("--grid = 1"), std::string::npos);
  // A push at or after the run's end (it once "held to 40 N s": nothing came), or too close to it to see a
  // fall: refused, naming the times.
  s = push_spec();
  s.base.duration = 2.05;
  EXPECT_NE(error_of(s).find("--vary push: the push ends at 2.1 s (push.time + push.duration) and the run at "
                             "2.05 s"),
            std::string::npos)
      << error_of(s);
  s.base.duration = 2.3;
  EXPECT_NE(error_of(s).find("--vary push: the push ends at 2.1 s"), std::string::npos) << error_of(s);
  s.base.duration = 2.6;
  EXPECT_EQ(error_of(s), "");
}

}  // namespace
}  // namespace gaitsweep::search
