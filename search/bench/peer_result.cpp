#include "search/bench/peer_result.hpp"

#include <algorithm>
#include <map>

#include "engine/config_error.hpp"
#include "search/bench/search_bench.hpp"

namespace gaitsweep::search {
namespace {

// The field `key` of object `j`, which must be there with the type `is` accepts.
template <class Is>
const nlohmann::json& field(const nlohmann::json& j, const char* key, Is is, const char* expected,
                            const std::string& at) {
  if (!j.is_object()) throw engine::ConfigError(at + " is not a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) throw engine::ConfigError(at + ": " + key + " is missing");
  if (!is(*it)) throw engine::ConfigError(at + ": " + key + " = " + it->dump() + " is not " + expected);
  return *it;
}

bool is_number(const nlohmann::json& v) {
  return v.is_number();
}
bool is_count(const nlohmann::json& v) {
  return v.is_number_unsigned() || (v.is_number_integer() && v.get<long long>() >= 0);
}
bool is_string(const nlohmann::json& v) {
  return v.is_string();
}
bool is_array(const nlohmann::json& v) {
  return v.is_array();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

PeerResult peer_result_from_json(const nlohmann::json& j, const std::string& where) {
  PeerResult r;
  r.trials = field(j, "trials", is_count, "a count", where).get<std::uint64_t>();
  const nlohmann::json& strategies = field(j, "strategies", is_array, "an array", where);
  for (std::size_t i = 0; i < strategies.size(); ++i) {
    const std::string at = where + ": strategies[" + std::to_string(i) + "]";
    const nlohmann::json& s = strategies[i];
    r.strategies.push_back(
        {.strategy = field(s, "strategy", is_string, "a string", at).get<std::string>(),
         .cost_pct = field(s, "cost_pct_of_replicated_grid", is_number, "a number", at).get<double>(),
         .median_regret = field(s, "median_regret", is_number, "a number", at).get<double>(),
         .median_true_score = field(s, "median_true_score", is_number, "a number", at).get<double>(),
         .top5_overlap =
             field(s, "top5_overlap_of_two_seeds", is_count, "a count", at).get<std::uint64_t>()});
  }
  const nlohmann::json& runs = field(j, "runs", is_array, "an array", where);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const std::string at = where + ": runs[" + std::to_string(i) + "]";
    const nlohmann::json& x = runs[i];
    PeerRun run;
    run.strategy = field(x, "strategy", is_string, "a string", at).get<std::string>();
    run.seed = field(x, "seed", is_count, "a count", at).get<std::uint64_t>();
    run.simulated_seconds = field(x, "simulated_seconds", is_number, "a number", at).get<double>();
    run.runs = field(x, "runs", is_count, "a count", at).get<std::uint64_t>();
    run.true_score = field(x, "true_score", is_number, "a number", at).get<double>();
    run.regret = field(x, "regret", is_number, "a number", at).get<double>();
    for (const nlohmann::json& p : field(x, "top5", is_array, "an array", at)) {
      if (!p.is_string())
        throw engine::ConfigError(at + ": top5 holds " + p.dump() + ", not a point's JSON text");
      run.top5.push_back(p.get<std::string>());
    }
    for (const nlohmann::json& c : field(x, "convergence", is_array, "an array", at)) {
      if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
        throw engine::ConfigError(at + ": convergence holds " + c.dump() + ", not [seconds, true score]");
      run.convergence.emplace_back(c[0].get<double>(), c[1].get<double>());
    }
    if (x.contains("pick_truth_runs"))
      run.pick_truth_runs = field(x, "pick_truth_runs", is_count, "a count", at).get<std::uint64_t>();
    r.runs.push_back(std::move(run));
  }
  return r;
}

nlohmann::json to_json(const PeerResult& r) {
  nlohmann::json strategies = nlohmann::json::array(), runs = nlohmann::json::array();
  for (const PeerSummary& s : r.strategies)
    strategies.push_back({{"strategy", s.strategy},
                          {"cost_pct_of_replicated_grid", s.cost_pct},
                          {"median_regret", s.median_regret},
                          {"median_true_score", s.median_true_score},
                          {"top5_overlap_of_two_seeds", s.top5_overlap}});
  for (const PeerRun& x : r.runs) {
    nlohmann::json convergence = nlohmann::json::array();
    for (const auto& [t, v] : x.convergence) convergence.push_back(nlohmann::json::array({t, v}));
    nlohmann::json j = {{"strategy", x.strategy},
                        {"seed", x.seed},
                        {"simulated_seconds", x.simulated_seconds},
                        {"runs", x.runs},
                        {"true_score", x.true_score},
                        {"regret", x.regret},
                        {"top5", x.top5},
                        {"convergence", convergence}};
    if (x.pick_truth_runs) j["pick_truth_runs"] = *x.pick_truth_runs;
    runs.push_back(std::move(j));
  }
  return {{"strategies", strategies}, {"runs", runs}, {"trials", r.trials}};
}

void score_peer_picks(PeerResult& r, const sim::A1Model& model, const std::string& space,
                      const nlohmann::json& truth, double true_best, int threads,
                      const std::filesystem::path& scratch) {
  std::map<std::string, std::vector<double>> regrets, scores;
  for (PeerRun& run : r.runs) {
    if (run.top5.empty()) continue;
    const PickTruth t = truth_at_pick(model, space, truth, run.top5.front(), threads, scratch);
    run.true_score = t.mean;
    run.regret = (true_best - t.mean) / true_best;
    run.pick_truth_runs = t.runs;
    regrets[run.strategy].push_back(run.regret);
    scores[run.strategy].push_back(t.mean);
  }
  for (PeerSummary& s : r.strategies) {
    if (!regrets.count(s.strategy)) continue;
    s.median_regret = median(regrets[s.strategy]);
    s.median_true_score = median(scores[s.strategy]);
  }
}

}  // namespace gaitsweep::search
