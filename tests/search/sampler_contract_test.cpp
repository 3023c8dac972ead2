// The sampler contract (search/sampler.hpp), checked for every sampler of the registry and for a small
// adaptive one written here: an interrupted-and-resumed search equals an uninterrupted one, the batch size
// does not matter, and 1 thread equals 2 threads.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "engine/executor.hpp"
#include "engine/presets.hpp"
#include "engine/records/candidate_table.hpp"
#include "engine/records/results_log.hpp"
#include "search/record_filter.hpp"
#include "search/sampler.hpp"
#include "search/sweep.hpp"
#include "test_support.hpp"

namespace gaitsweep::search {
namespace {
namespace fs = std::filesystem;

// A hill climber over a grid of the spec's first two dimensions: each generation proposes up to three
// unvisited neighbours of the best point so far and waits for all of them before the next generation.
class HillClimb final : public Sampler {
 public:
  explicit HillClimb(const SearchSpec& spec) : spec_(spec) {
    const std::size_t n0 = spec.dimensions[0].values.size(), n1 = spec.dimensions[1].values.size();
    best_ = {n0 / 2, n1 / 2};
    queue_.push_back(best_);
  }
  std::optional<Candidate> ask() override {
    if (queue_.empty()) return std::nullopt;
    const auto [i, j] = queue_.front();
    queue_.erase(queue_.begin());
    visited_.insert({i, j});
    ++outstanding_;
    Candidate c;
    c.index = next_index_++;
    c.gait_index = 0;
    c.values = {spec_.dimensions[0].values[i], spec_.dimensions[1].values[j]};
    cells_[c.index] = {i, j};
    return c;
  }
  void tell(const Candidate& c, const engine::RunRecord& r) override {
    --outstanding_;
    const double score = engine::ranking_objective(r).value_or(-1e300);
    if (score > best_score_ || (score == best_score_ && c.index < best_index_)) {
      best_score_ = score;
      best_index_ = c.index;
      best_ = cells_.at(c.index);
    }
    if (outstanding_ == 0 && queue_.empty() && generation_ < 5)
      next_generation();  // the whole generation is told
  }
  [[nodiscard]] bool exhausted() const override { return queue_.empty() && outstanding_ == 0; }
  [[nodiscard]] bool adaptive() const override { return true; }

 private:
  void next_generation() {
    ++generation_;
    const long n0 = static_cast<long>(spec_.dimensions[0].values.size());
    const long n1 = static_cast<long>(spec_.dimensions[1].values.size());
    const std::pair<long, long> steps[] = {{1, 0}, {0, 1},   {-1, 0}, {0, -1},
                                           {1, 1}, {-1, -1}, {1, -1}, {-1, 1}};
    for (const auto& [di, dj] : steps) {
      const long i = static_cast<long>(best_.first) + di, j = static_cast<long>(best_.second) + dj;
      if (i < 0 || j < 0 || i >= n0 || j >= n1) continue;
      const std::pair<std::size_t, std::size_t> cell{i, j};
      if (visited_.count(cell)) continue;
      queue_.push_back(cell);
      if (queue_.size() == 3) break;
    }
  }

  const SearchSpec& spec_;
  std::vector<std::pair<std::size_t, std::size_t>> queue_;
  std::set<std::pair<std::size_t, std::size_t>> visited_;
  std::map<std::uint64_t, std::pair<std::size_t, std::size_t>> cells_;
  std::pair<std::size_t, std::size_t> best_;
  double best_score_ = -1e301;
  std::uint64_t best_index_ = 0;
  std::uint64_t next_index_ = 0;
  int outstanding_ = 0;
  int generation_ = 0;
};

// Scores a scenario without simulating it (a smooth bowl over g_c and h), and can stop the sweep after a
// given number of runs: the interruption lands exactly there.
class SyntheticExecutor final : public engine::Executor {
 public:
  SyntheticExecutor(std::atomic<bool>* stop, long stop_after) : stop_(stop), stop_after_(stop_after) {}
  std::vector<std::optional<engine::RunResult>> run(const std::vector<engine::Scenario>& batch,
                                                    const std::atomic<bool>* stop) override {
    std::vector<std::optional<engine::RunResult>> out(batch.size());
    for (std::size_t i = 0; i < batch.size(); ++i) {
      if (stop && stop->load()) break;
      engine::RunResult r;
      const gaits::GaitParams& p = batch[i].params;
      // A bowl, plus replicate noise (racing has something to decide), scaled by the duration (halving).
      r.objective = (100 - 1e5 * std::pow(p.foot.g_c - 0.06, 2) - 1e5 * std::pow(p.foot.h - 0.25, 2) +
                     4 * std::sin(1.7 * static_cast<double>(batch[i].replicate) + 300 * p.foot.g_c)) *
                    batch[i].duration / 0.05;
      r.v_base = r.objective / 500;
      // A trade-off for the multi-objective samplers: faster at higher g_c, dearer at higher g_c and h.
      r.v_forward = 10 * p.foot.g_c + 0.01 * std::sin(2.3 * static_cast<double>(batch[i].replicate));
      r.cot = 0.5 + 20 * p.foot.g_c * p.foot.g_c / p.foot.h +
              0.02 * std::cos(1.1 * static_cast<double>(batch[i].replicate));
      out[i] = r;
      if (++ran_ == stop_after_ && stop_) stop_->store(true);
    }
    return out;
  }
  [[nodiscard]] int workers() const override { return 2; }

 private:
  std::atomic<bool>* stop_;
  long stop_after_;
  long ran_ = 0;
};

SearchSpec spec_for(const std::string& sampler) {
  nlohmann::json j = {{"base", {{"duration", 0.05}}},
                      {"gaits", {"trot"}},
                      {"dimensions",
                       {{{"name", "g_c"}, {"values", {0.03, 0.04, 0.05, 0.06, 0.07}}},
                        {{"name", "h"}, {"values", {0.24, 0.25, 0.26, 0.27, 0.28}}}}},
                      {"validate", false}};
  if (sampler.starts_with("validated")) {
    // The validation stage after the search: three contenders and the incumbent, raced on 2 to 8 fresh
    // replicates.
    j["validate"] = {{"top", 3}, {"replicates", 2}, {"max_replicates", 8}};
    if (sampler == "validated_futility")  // long enough to judge futility (from 16 replicates on)
      j["validate"] = {{"top", 2}, {"replicates", 16}, {"max_replicates", 64}, {"futility", true}};
    if (sampler == "validated_halving") {
      j["halving"] = {{"durations", {0.02, 0.05}}, {"eta", 3}};
      j["replicates"] = 2;
    }
  } else if (sampler == "refine") {
    // Per-point starts, the refinement's rounds and poll on the grid, then a validation with a tolerance and
    // a hold-out.
    j["starts"] = "per_point";
    j["refine"] = {{"keep", {6, 2}}, {"replicates", {2, 4}}, {"poll", 1}};
    j["validate"] = {
        {"top", 2}, {"replicates", 2}, {"max_replicates", 4}, {"tolerance", 0.01}, {"holdout", 3}};
  } else if (sampler == "refine_lhs") {
    // A Latin hypercube over a continuous h, refined with moves clamped onto its bounds.
    j["sampler"] = "lhs";
    j["trials"] = 6;
    j["dimensions"][1] = {{"name", "h"}, {"min", 0.24}, {"max", 0.28}};
    j["refine"] = {{"keep", {3, 1}}, {"replicates", {2, 3}}, {"poll", 1}, {"step", 0.5}};
  } else if (sampler == "random") {
    j["sampler"] = "random";
    j["trials"] = 9;
  } else if (sampler == "race") {
    j["race"] = {{"min_replicates", 2}, {"max_replicates", 8}, {"eta", 2}};
  } else if (sampler == "halving") {
    j["halving"] = {{"durations", {0.02, 0.05}}, {"eta", 3}};
    j["replicates"] = 2;
  } else if (sampler == "nsga2" || sampler == "front_grid") {
    // A multi-objective search: its screen (NSGA-II over a continuous h, or the grid), then its front on
    // fresh replicates.
    j.erase("validate");
    j["objectives"] = {{{"metric", "v_forward"}, {"goal", "max"}, {"reference", 0}},
                       {{"metric", "cot"}, {"goal", "min"}, {"reference", 3}}};
    j["front"] = {{"holdout", 3}, {"max_points", 3}};
    if (sampler == "nsga2") {
      j["sampler"] = "nsga2";
      j["dimensions"][1] = {{"name", "h"}, {"min", 0.24}, {"max", 0.28}};
      j["nsga2"] = {{"generations", 3}, {"popsize", 4}};
      j["replicates"] = 2;
      j["seed"] = 3;
    }
  } else if (sampler == "cmaes") {
    j["sampler"] = "cmaes";
    j["dimensions"][1] = {{"name", "h"}, {"min", 0.24}, {"max", 0.28}};
    j["cmaes"] = {{"generations", 10}, {"restarts", 1}};
    j["replicates"] = 2;
    j["seed"] = 5;
  }
  return parse_search_spec(j, sampler);
}

struct Case {
  std::string name;
  std::function<std::unique_ptr<Sampler>(const SearchSpec&)> make;
};

std::vector<Case> registry() {
  return {{"grid", [](const SearchSpec& s) { return make_sampler(s); }},
          {"random", [](const SearchSpec& s) { return make_sampler(s); }},
          {"hill_climb", [](const SearchSpec& s) { return std::make_unique<HillClimb>(s); }},
          {"race", [](const SearchSpec& s) { return make_sampler(s); }},
          {"halving", [](const SearchSpec& s) { return make_sampler(s); }},
          {"cmaes", [](const SearchSpec& s) { return make_sampler(s); }},
          {"nsga2", [](const SearchSpec& s) { return make_sampler(s); }},
          {"front_grid", [](const SearchSpec& s) { return make_sampler(s); }},
          {"validated", [](const SearchSpec& s) { return make_sampler(s); }},
          {"refine", [](const SearchSpec& s) { return make_sampler(s); }},
          {"refine_lhs", [](const SearchSpec& s) { return make_sampler(s); }},
          {"validated_halving", [](const SearchSpec& s) { return make_sampler(s); }},
          {"validated_futility", [](const SearchSpec& s) { return make_sampler(s); }}};
}

// The log after a sweep that is stopped after each of `stops` runs (counted per process) and resumed until
// it completes.
std::string sweep(const Case& c, const std::string& folder, std::size_t batch, std::vector<long> stops = {}) {
  const SearchSpec spec = spec_for(c.name);
  const fs::path dir = testing::scratch_dir("contract") / folder;
  fs::remove_all(dir);
  stops.push_back(-1);
  for (long stop_after : stops) {
    std::atomic<bool> stop{false};
    SyntheticExecutor executor(&stop, stop_after);
    SweepOptions o;
    o.out_dir = dir;
    o.batch_size = batch;
    o.stop = &stop;
    o.sampler = c.make;
    const SweepOutcome out = run_sweep(spec, executor, o);
    EXPECT_EQ(out.interrupted, stop_after > 0) << c.name << " " << folder;
  }
  return testing::slurp(dir / "results.jsonl");
}

TEST(SamplerContract, ResumedEqualsUninterruptedAndBatchSizeDoesNotMatter) {
  for (const Case& c : registry()) {
    const std::string reference = sweep(c, c.name + "_ref", 64);
    ASSERT_FALSE(reference.empty()) << c.name;
    const std::size_t lines = static_cast<std::size_t>(std::count(reference.begin(), reference.end(), '\n'));
    EXPECT_GE(lines, 8u) << c.name;  // random: 9 draws, one of which repeats a point
    for (std::size_t batch : {1, 2, 5})
      EXPECT_EQ(sweep(c, c.name + "_b" + std::to_string(batch), batch), reference)
          << c.name << " batch " << batch;
    EXPECT_EQ(sweep(c, c.name + "_k1", 4, {1}), reference) << c.name << " killed after 1";
    EXPECT_EQ(sweep(c, c.name + "_k3", 2, {3, 2, 1}), reference) << c.name << " killed three times";
    EXPECT_EQ(sweep(c, c.name + "_k5", 64, {5}), reference) << c.name << " killed mid-batch";
  }
}

TEST(SamplerContract, TheAdaptiveSamplerReallyAdapts) {
  // It climbs towards the bowl's best (g_c 0.06, h 0.25) from the centre (0.05, 0.26).
  const std::string log = sweep(registry()[2], "adapts", 8);  // hill_climb
  EXPECT_NE(log.find("\"g_c\":0.06,\"h\":0.25"), std::string::npos) << log.substr(0, 400);
  EXPECT_EQ(log.find("\"g_c\":0.03,\"h\":0.28"), std::string::npos);  // the far corner is never tried
}

TEST(SamplerContract, OneThreadEqualsTwoThreadsInRealRuns) {
  const sim::A1Model model = sim::default_a1_model();
  for (const Case& c : registry()) {
    // Thread independence is the executor's and the sweep's: four samplers show it; the longer CMA-ES and
    // halving searches keep to the synthetic executor above.
    if (c.name == "cmaes" || c.name == "halving") continue;
    std::string logs[2];
    for (int threads : {1, 2}) {
      const fs::path dir = testing::scratch_dir("contract") / (c.name + "_threads" + std::to_string(threads));
      fs::remove_all(dir);
      engine::LocalExecutor executor(model, threads);
      SweepOptions o;
      o.out_dir = dir;
      o.batch_size = 3;
      o.sampler = c.make;
      (void)run_sweep(spec_for(c.name), executor, o);
      logs[threads - 1] = testing::slurp(dir / "results.jsonl");
    }
    EXPECT_FALSE(logs[0].empty());
    EXPECT_EQ(logs[0], logs[1]) << c.name;
  }
}

// Racing spends its replicates on the points that are still in the race.
TEST(SamplerContract, RacingGivesTheSurvivorsMoreReplicates) {
  const std::string log = sweep(registry()[3], "race_counts", 16);
  EXPECT_FALSE(log.empty());
  std::map<std::uint64_t, int> runs;
  std::vector<engine::RunRecord> records;
  (void)engine::for_each_record(testing::scratch_dir("contract") / "race_counts" / "results.jsonl",
                                [&](const engine::RunRecord& r) { records.push_back(r); });
  for (const engine::RunRecord& r : records) ++runs[r.candidate];
  ASSERT_EQ(runs.size(), 25u);  // every point of the 5 x 5 grid ran
  int most = 0, least = 100;
  for (const auto& [p, n] : runs) {
    most = std::max(most, n);
    least = std::min(least, n);
  }
  EXPECT_EQ(least, 2);  // min_replicates
  EXPECT_EQ(most, 8);   // max_replicates, for the last survivors
  // 25 points x 2, the best 13 to 4, the best 7 to 8: 104 runs instead of the 200 of 8 replicates each.
  EXPECT_EQ(records.size(), 25u * 2 + 13u * 2 + 7u * 4);
}

TEST(SamplerContract, HalvingRunsFewerPointsAtTheLongerRung) {
  (void)sweep(registry()[4], "halving_rungs", 16);
  std::map<double, std::set<std::uint64_t>> points;
  (void)engine::for_each_record(
      testing::scratch_dir("contract") / "halving_rungs" / "results.jsonl",
      [&](const engine::RunRecord& r) { points[r.rung.value_or(-1)].insert(r.candidate); });
  ASSERT_EQ(points.size(), 2u);
  EXPECT_EQ(points[0.02].size(), 25u);
  EXPECT_EQ(points[0.05].size(), 8u);  // 25 / eta 3
}

TEST(SamplerContract, CmaesClimbsTheBowl) {
  (void)sweep(registry()[5], "cmaes_climb", 16);
  // Popsize 4 + floor(3 ln 2) = 6: generation k holds points 6k .. 6k + 5 (2 replicates each).
  std::map<std::uint64_t, std::vector<double>> by_generation;
  (void)engine::for_each_record(
      testing::scratch_dir("contract") / "cmaes_climb" / "results.jsonl",
      [&](const engine::RunRecord& r) { by_generation[r.candidate / 6].push_back(r.result.objective); });
  auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  ASSERT_GE(by_generation.size(), 10u);
  EXPECT_GT(mean(by_generation[9]), mean(by_generation[0]) + 5);
  EXPECT_GT(mean(by_generation[9]), 90.0);  // near the top of the bowl (100, noise +-4)
}

TEST(SamplerContract, AnAdaptiveSamplerRefusesShards) {
  SweepOptions o;
  o.out_dir = testing::scratch_dir("contract") / "shards";
  o.shard = Shard{0, 2};
  o.sampler = registry()[2].make;
  std::atomic<bool> stop{false};
  SyntheticExecutor executor(&stop, -1);
  try {
    (void)run_sweep(spec_for("hill_climb"), executor, o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be split into independent shards"), std::string::npos);
  }
}

// An adaptive search's log is checked line by line as a grid's is: each line's run id is recomputed from the
// candidate, replicate and rung it states and the point the sampler gives that candidate. A tampered line is
// named (FILE:LINE: why), never counted, and its run is run again, so the resumed folder equals the
// untouched one.
TEST(SamplerContract, TamperedAdaptiveLinesAreNamedNeverCountedAndRunAgain) {
  const std::vector<Case> cases = registry();
  const std::string grid_log = sweep(cases[0], "tamper_grid_source", 64);
  const nlohmann::json grid_line = nlohmann::json::parse(grid_log.substr(0, grid_log.find('\n')));
  for (const std::string name : {"race", "halving", "cmaes"}) {
    const Case& c = *std::find_if(cases.begin(), cases.end(), [&](const Case& k) { return k.name == name; });
    const std::string reference = sweep(c, "tamper_" + name + "_ref", 64);
    const SearchSpec spec = spec_for(name);
    std::vector<nlohmann::json> lines;
    for (std::size_t at = 0, next; (next = reference.find('\n', at)) != std::string::npos; at = next + 1)
      lines.push_back(nlohmann::json::parse(reference.substr(at, next - at)));
    ASSERT_GT(lines.size(), 12u) << name;
    // Edits a real line (its run is then missing) or adds a forged one.
    std::vector<nlohmann::json> tampered = lines;
    std::vector<std::string> expect;  // a word of each rejection, in line order
    ASSERT_EQ(lines[1].value("replicate", 0), 1) << name;
    tampered[1]["replicate"] = 0;  // the run claimed as another replicate of its point
    expect.push_back("is not this search's");
    if (name != "cmaes") {
      tampered[3]["candidate"] =
          (lines[3].value("candidate", lines[3]["index"].get<std::uint64_t>()) + 1) % 25;
      expect.push_back("is another point");
    } else {
      tampered[3]["point"]["g_c"] = lines[3]["point"]["g_c"].get<double>() + 1e-3;  // another point
      expect.push_back("is not this search's");
    }
    if (name == "halving") {
      tampered[5]["rung"] = 0.03;  // a duration no rung has
      expect.push_back("halving.durations");
    } else {
      tampered[5]["rung"] = 0.02;  // a rung in a search without halving
      expect.push_back("without halving");
    }
    nlohmann::json forged = lines[7];  // the best objective ever, on a made-up run id
    forged["objective"] = 999.0;
    forged["run_id"] = "0123456789abcdef";
    tampered.push_back(forged);
    expect.push_back("is not this search's");
    nlohmann::json fifth = grid_line;  // a grid search's line, as a replicate the search never asks
    fifth["replicate"] = 9;
    tampered.push_back(fifth);
    expect.push_back("is outside this search");

    const fs::path dir = testing::scratch_dir("contract") / ("tamper_" + name);
    fs::remove_all(dir);
    fs::create_directories(dir);
    fs::copy_file(testing::scratch_dir("contract") / ("tamper_" + name + "_ref") / "search.json",
                  dir / "search.json");
    std::string text;
    for (const nlohmann::json& j : tampered) text += j.dump() + "\n";
    std::ofstream(dir / "results.jsonl", std::ios::binary) << text;

    SyntheticExecutor executor(nullptr, -1);
    SweepOptions o;  // the spec's own sampler, as gaitsweep search runs it
    o.out_dir = dir;
    const SweepOutcome out = run_sweep(spec, executor, o);
    ASSERT_EQ(out.rejected.size(), expect.size()) << name;
    const std::vector<std::size_t> numbers = {2, 4, 6, lines.size() + 1, lines.size() + 2};
    for (std::size_t k = 0; k < expect.size(); ++k) {
      const std::string& why = out.rejected[k];
      EXPECT_NE(why.find("results.jsonl:" + std::to_string(numbers[k]) + ": "), std::string::npos)
          << name << ": " << why;
      EXPECT_NE(why.find(expect[k]), std::string::npos) << name << ": " << why;
    }
    EXPECT_EQ(out.progress.ran, 3u) << name;  // the three edited runs, and nothing else, ran again
    // What the folder reports equals what the untouched search reports.
    const auto table = [&](const fs::path& folder) {
      std::string rows;
      for (const engine::CandidateRow& r :
           engine::candidate_table(folder / "results.jsonl", spec.gaits, spec.score, record_filter(spec)))
        rows += engine::to_json(r, spec.score).dump() + "\n";
      return rows;
    };
    EXPECT_EQ(table(dir), table(testing::scratch_dir("contract") / ("tamper_" + name + "_ref"))) << name;
    for (const engine::CandidateRow& r :
         engine::candidate_table(dir / "results.jsonl", spec.gaits, spec.score, record_filter(spec)))
      EXPECT_LT(r.stats.max, 999.0) << name;  // the forged objective is never counted
  }
}

}  // namespace
}  // namespace gaitsweep::search
