#include "engine/records/run_record.hpp"

#include <cstdio>
#include <fstream>

#include <gtest/gtest.h>

#include "engine/presets.hpp"
#include "engine/records/results_log.hpp"
#include "engine/run.hpp"
#include "engine/run_result_json.hpp"
#include "test_support.hpp"

namespace gaitsweep::engine {
namespace {

RunRecord sample(std::uint64_t index, double objective, RunStatus status = RunStatus::finished) {
  RunRecord r;
  char id[17];
  std::snprintf(id, sizeof id, "%016llx", static_cast<unsigned long long>(0xabc0000 + index));
  r.run_id = id;
  r.index = index;
  r.gait = "trot";
  r.point = {{"g_c", 0.05}, {"h", 0.27}};
  r.result.status = status;
  r.result.objective = objective;
  return r;
}

TEST(RunRecord, AResultLineRoundTripsByteForByte) {
  Scenario s;
  s.params = preset_params("walk");
  s.duration = 1.0;
  RunRecord r = sample(7, 0);
  r.result = run_scenario(sim::default_a1_model(), s);
  r.result.fall_time.reset();
  const std::string line = to_json(r).dump();
  const RunRecord back = run_record_from_json(nlohmann::json::parse(line), "test");
  EXPECT_EQ(to_json(back).dump(), line);
  EXPECT_EQ(back.point_value("h"), 0.27);
  EXPECT_FALSE(back.point_value("w").has_value());
  // A failed run keeps its reason; a null metric stays null.
  r.result.status = RunStatus::failed;
  r.result.failure = "non-finite joint angle at t = 0.5 s";
  r.result.cot.reset();
  const RunRecord failed = run_record_from_json(to_json(r), "test");
  EXPECT_EQ(failed.result.failure, r.result.failure);
  EXPECT_FALSE(failed.result.cot.has_value());
}

TEST(RunRecord, MalformedLinesAreRefusedByField) {
  nlohmann::json j = to_json(sample(1, 2));
  j["index"] = -3;
  EXPECT_THROW((void)run_record_from_json(j, "x"), std::invalid_argument);
  j = to_json(sample(1, 2));
  j["status"] = "asleep";
  try {
    (void)run_record_from_json(j, "log:4");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("log:4: status"), std::string::npos);
  }
  j = to_json(sample(1, 2));
  j["v_base"] = "fast";
  EXPECT_THROW((void)run_record_from_json(j, "x"), std::invalid_argument);
}

TEST(RunRecord, TheBestPerGaitIsTheHighestObjectiveAndTiesGoToTheLowerIndex) {
  BestPerGait best(2);
  best.offer(sample(3, 10));
  best.offer(sample(1, 10));  // same objective, lower index: wins even when told later
  best.offer(sample(5, 9));
  best.offer(sample(6, 99, RunStatus::failed));  // failed runs never rank
  RunRecord other = sample(2, 4);
  other.gait_index = 1;
  best.offer(other);
  ASSERT_TRUE(best.best(0).has_value());
  EXPECT_EQ(best.best(0)->index, 1u);
  EXPECT_EQ(best.best(1)->index, 2u);
  EXPECT_TRUE(ranks_above(sample(9, 1), sample(0, 0.5)));
  EXPECT_TRUE(ranks_above(sample(9, 0), sample(0, 5, RunStatus::failed)));
}

TEST(ResultsLog, RecordsAreReadInIndexOrderAndBadLinesAreNamed) {
  const std::filesystem::path dir = testing::scratch_dir("run_record");
  const std::filesystem::path log = dir / "results.jsonl";
  std::filesystem::remove(log);
  {
    std::ofstream out(log);
    out << to_json(sample(2, 1)).dump() << '\n'
        << "{\"not\": \"a record\"}\n"
        << to_json(sample(0, 3)).dump() << '\n'
        << to_json(sample(1, 2)).dump();  // torn: no newline
  }
  std::vector<std::uint64_t> order;
  LogScan scan;
  EXPECT_EQ(for_each_record_sorted(
                log, [&](const RunRecord& r) { order.push_back(r.index); }, &scan),
            2u);
  EXPECT_EQ(order, (std::vector<std::uint64_t>{0, 2}));
  EXPECT_EQ(scan.torn, 1);
  ASSERT_EQ(scan.rejected.size(), 1u);
  EXPECT_NE(scan.rejected[0].find("results.jsonl:2: run_id is missing"), std::string::npos);
}

// A duplicated line is counted once; a filter (the folder's spec) keeps out lines of another search.
TEST(ResultsLog, DuplicatesAndForeignLinesAreNotCounted) {
  const std::filesystem::path log = testing::scratch_dir("run_record") / "dup.jsonl";
  std::filesystem::remove(log);
  {
    std::ofstream out(log);
    out << to_json(sample(0, 3)).dump() << '\n'
        << to_json(sample(1, 2)).dump() << '\n'
        << to_json(sample(0, 3)).dump() << '\n';
    RunRecord foreign = sample(2, 999);
    foreign.gait = "gallop";
    out << to_json(foreign).dump() << '\n';
  }
  std::vector<std::uint64_t> seen;
  LogScan scan;
  const RecordFilter filter = [](const RunRecord& r) -> std::optional<std::string> {
    if (r.gait != "trot") return "gait " + r.gait + " is not this search's";
    return std::nullopt;
  };
  EXPECT_EQ(for_each_record_sorted(
                log, [&](const RunRecord& r) { seen.push_back(r.index); }, &scan, filter),
            2u);
  EXPECT_EQ(seen, (std::vector<std::uint64_t>{0, 1}));
  ASSERT_EQ(scan.rejected.size(), 2u);
  EXPECT_NE(scan.rejected[0].find("dup.jsonl:3: run 000000000abc0000 duplicates line 1"), std::string::npos)
      << scan.rejected[0];
  EXPECT_NE(scan.rejected[1].find("dup.jsonl:4: gait gallop is not this search's"), std::string::npos)
      << scan.rejected[1];
}

}  // namespace
}  // namespace gaitsweep::engine
