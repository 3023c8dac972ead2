#include "search/bench/front_bench.hpp"

#include <algorithm>

#include "engine/config_error.hpp"
#include "engine/executor.hpp"
#include "engine/records/results_log.hpp"
#include "search/front.hpp"
#include "search/search_spec.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::search {
namespace {

double median_of(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

nlohmann::json space_spec(const std::string& space) {
  nlohmann::json j = search_preset("front-trot");
  for (const char* gait : {"bound", "gallop"})
    if (space == std::string("front-") + gait) {
      j["gaits"] = {std::string(gait) + "/hand"};
      j["description"] = std::string("the front-trot preset's keys for ") + gait;
      return j;
    }
  if (space != "front-trot")
    throw engine::ConfigError("--space " + space +
                              " is not a front space; accepted: front-trot, front-bound, front-gallop");
  return j;
}

// The strategies at the preset's budget: its own NSGA-II, and random and Latin hypercube screens of as many
// points, each with the same front validation.
std::vector<std::pair<std::string, nlohmann::json>> strategies(const nlohmann::json& preset) {
  const std::uint64_t points = (preset["nsga2"]["generations"].get<std::uint64_t>() + 1) *
                               preset["nsga2"]["popsize"].get<std::uint64_t>();
  nlohmann::json random = preset, lhs = preset;
  random.erase("nsga2");
  random["sampler"] = "random";
  random["trials"] = points;
  lhs.erase("nsga2");
  lhs["sampler"] = "lhs";
  lhs["trials"] = points;
  return {{"nsga2 (front-trot preset's keys)", preset},
          {"random, " + std::to_string(points) + " points", random},
          {"lhs, " + std::to_string(points) + " points", lhs}};
}

}  // namespace

std::vector<std::string> front_bench_space_names() {
  return {"front-trot", "front-bound", "front-gallop"};
}

bool is_front_bench_space(const std::string& name) {
  const std::vector<std::string> names = front_bench_space_names();
  return std::find(names.begin(), names.end(), name) != names.end();
}

FrontBenchResult run_front_bench(const sim::A1Model& model, const std::string& space, int seeds, int threads,
                                 const std::filesystem::path& out, const std::string& filter) {
  FrontBenchResult result;
  result.space = space;
  const nlohmann::json preset = space_spec(space);
  result.description = preset.value("description", "");
  engine::LocalExecutor executor(model, threads);
  for (const auto& [name, keys] : strategies(preset)) {
    if (!filter.empty() && name.find(filter) == std::string::npos) continue;
    FrontBenchRow row;
    row.strategy = name;
    for (int seed = 0; seed < seeds; ++seed) {
      nlohmann::json j = keys;
      j["seed"] = seed;
      j["base"]["seed"] = seed;
      const SearchSpec spec = parse_search_spec(j, "front bench " + name);
      const std::filesystem::path dir =
          out / space / (name.substr(0, name.find_first_of(" ,")) + "-seed" + std::to_string(seed));
      std::filesystem::remove_all(dir);
      SweepOptions o;
      o.out_dir = dir;
      (void)run_sweep(spec, executor, o);
      const engine::Front front = read_front(spec, dir);
      const engine::GaitFront& g = front.gaits.at(0);
      row.hypervolume.push_back(g.hypervolume.value_or(0.0));
      // The same points as the screen saw them: how much of the front was the screen's luck.
      std::vector<std::vector<double>> screen;
      const std::optional<std::vector<double>> reference = reference_point(spec);
      std::size_t on_front = 0;
      for (const engine::FrontPoint& p : g.points) {
        on_front += p.status == engine::FrontStatus::front;
        screen.push_back(evaluation_of(spec, p.screen).f);
      }
      row.screen_hypervolume.push_back(reference ? hypervolume(screen, *reference) : 0.0);
      row.front_points.push_back(on_front);
      std::uint64_t runs = 0;
      (void)engine::for_each_record(dir / "results.jsonl", [&](const engine::RunRecord&) { ++runs; });
      row.runs.push_back(runs);
    }
    row.median = median_of(row.hypervolume);
    result.rows.push_back(std::move(row));
  }
  return result;
}

nlohmann::json to_json(const FrontBenchResult& r) {
  nlohmann::json rows = nlohmann::json::array();
  for (const FrontBenchRow& row : r.rows)
    rows.push_back({{"strategy", row.strategy},
                    {"hypervolume", row.hypervolume},
                    {"screen_hypervolume", row.screen_hypervolume},
                    {"front_points", row.front_points},
                    {"runs", row.runs},
                    {"median_hypervolume", row.median}});
  return {{"space", r.space}, {"description", r.description}, {"rows", rows}};
}

}  // namespace gaitsweep::search
