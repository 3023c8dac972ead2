#include "engine/scheduler.hpp"

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"

namespace gaitsweep::engine {
namespace {

std::vector<Scenario> batch() {
  std::vector<Scenario> out;
  for (const char* g : {"trot", "pronk", "walk", "bound", "pace", "gallop"}) {
    Scenario s;
    s.preset = g;
    s.params = preset_params(g);
    s.duration = 1.0;
    s.stop_on_fall = true;
    out.push_back(s);
  }
  return out;
}

TEST(Scheduler, ResultsDoNotDependOnTheThreadCount) {
  const sim::A1Model model = sim::default_a1_model();
  const std::vector<Scenario> scenarios = batch();
  std::vector<std::string> serial;
  for (const Scenario& s : scenarios) serial.push_back(to_json(run_scenario(model, s)).dump());
  for (int threads : {1, 2, 4}) {
    const std::vector<RunResult> r = Scheduler(threads).run_batch(model, scenarios);
    ASSERT_EQ(r.size(), scenarios.size());
    for (std::size_t i = 0; i < r.size(); ++i)
      EXPECT_EQ(to_json(r[i]).dump(), serial[i]) << threads << " " << i;
  }
}

TEST(Scheduler, AnInvalidScenarioFailsAloneAndTheOthersRun) {
  const sim::A1Model model = sim::default_a1_model();
  std::vector<Scenario> scenarios = batch();
  scenarios[1].duration = -1;
  const std::vector<RunResult> r = Scheduler(2).run_batch(model, scenarios);
  EXPECT_EQ(r[1].status, RunStatus::failed);
  EXPECT_NE(r[1].failure.find("duration = -1"), std::string::npos);
  EXPECT_EQ(r[0].status, RunStatus::finished);
  EXPECT_GT(r[2].steps, 900);
}

TEST(Scheduler, StopSkipsRunsNotStarted) {
  const sim::A1Model model = sim::default_a1_model();
  std::atomic<bool> stop{true};
  std::vector<bool> ran;
  (void)Scheduler(2).run_batch(model, batch(), &stop, &ran);
  ASSERT_EQ(ran.size(), 6u);
  for (bool b : ran) EXPECT_FALSE(b);
}

}  // namespace
}  // namespace gaitsweep::engine
