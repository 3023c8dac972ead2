// Whether a folder's search is finished, replayed from its log: false while its validation is cut short
// (and then its summaries give no verdict), true once resumed to the end; nothing is simulated to know it.

#include "search/search_finished.hpp"

#include <atomic>
#include <filesystem>

#include <gtest/gtest.h>

#include "model_support.hpp"
#include "reports/validation_summary.hpp"
#include "search/record_filter.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {

using testing::model;

TEST(SearchFinished, AValidationCutShortIsPartialAndGivesNoVerdict) {
  const SearchSpec spec = parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 0.5},
    "gaits": ["trot"], "dimensions": [{"name": "g_c", "values": [0.04, 0.06]}],
    "validate": {"top": 2, "replicates": 2, "max_replicates": 4}})"),
                                            "test");
  const std::filesystem::path dir = testing::scratch_dir("search_finished") / "cut";
  std::filesystem::remove_all(dir);
  SweepOptions o;
  o.out_dir = dir;
  o.threads = 1;
  o.batch_size = 1;
  std::atomic<bool> stop{false};
  o.stop = &stop;
  o.on_progress = [&](const SweepProgress& p) { stop = p.ran >= 4; };  // the 2 search runs and 2 fresh ones
  ASSERT_TRUE(run_sweep(model(), spec, o).interrupted);
  const std::filesystem::path log = dir / "results.jsonl";
  EXPECT_FALSE(search_finished(spec, log));
  engine::SearchOutputsSpec partial = outputs_spec(spec);
  partial.finished = false;
  const nlohmann::json v = reports::to_json(reports::validation_summaries(log, partial).at(0).value());
  ASSERT_TRUE(v.is_object());
  EXPECT_TRUE(v["partial"].get<bool>());
  EXPECT_FALSE(v["decided"].get<bool>());
  EXPECT_EQ(v["verdict"].get<std::string>().rfind("partial: the validation was interrupted", 0), 0u)
      << v.dump(2);

  o.stop = nullptr;
  o.on_progress = nullptr;
  ASSERT_FALSE(run_sweep(model(), spec, o).interrupted);
  EXPECT_TRUE(search_finished(spec, log));
  const nlohmann::json done =
      reports::to_json(reports::validation_summaries(log, outputs_spec(spec)).at(0).value());
  EXPECT_FALSE(done["partial"].get<bool>());
  EXPECT_EQ(done["verdict"].get<std::string>().find("partial"), std::string::npos);
  // A log with nothing in it is not a finished search.
  std::filesystem::remove(log);
  EXPECT_FALSE(search_finished(spec, log));
}

}  // namespace
}  // namespace gaitsweep::search
