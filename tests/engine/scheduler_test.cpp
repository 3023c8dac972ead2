#include "engine/scheduler.hpp"

#include <atomic>
#include <chrono>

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

// The search's --dry-run rates a thread by the time of each run on it: a run is timed from its start to its
// end on its own thread, and a run left unrun takes no time.
TEST(Scheduler, EachRunIsTimedOnItsThread) {
  const sim::A1Model model = sim::default_a1_model();
  std::vector<Scenario> scenarios = batch();
  scenarios.resize(2);
  scenarios[0].duration = 2.0;  // a trot: 2000 steps after the settle
  scenarios[1].duration = 0.1;  // a pronk: 100
  std::vector<double> seconds;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<RunResult> r = Scheduler(1).run_batch(model, scenarios, nullptr, nullptr, &seconds);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_EQ(seconds.size(), 2u);
  EXPECT_EQ(r[0].steps, 2000);
  EXPECT_GT(seconds[0], 0.0);
  EXPECT_GT(seconds[1], 0.0);
  // On one thread the runs follow each other inside the batch: their times add up to no more than its time
  // (an inequality of intervals, not a speed: it holds on any machine, however loaded).
  EXPECT_LE(seconds[0] + seconds[1], wall);
  std::atomic<bool> stop{true};
  (void)Scheduler(1).run_batch(model, scenarios, &stop, nullptr, &seconds);
  EXPECT_EQ(seconds, std::vector<double>(2, 0.0));
}

}  // namespace
}  // namespace gaitsweep::engine
