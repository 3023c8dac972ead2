#include "reports/energy_table.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <map>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "reports/training_curves.hpp"

namespace gaitsweep::reports {
namespace {

struct SeedColumn {
  double w_e, cot, speed;
};
// Table XI of the seed: no energy term, the low weight, the higher weight.
constexpr SeedColumn kSeed[] = {{0.0, 1.383, 5.485}, {0.008, 1.400, 5.382}, {0.032, 1.166, 4.610}};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string shortest(double v) {  // the shortest text that reads back as v
  char buf[32];
  return std::string(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// "mean ± sd (n)" of the values; "-" when there are none.
std::string spread(const std::vector<double>& v, int digits) {
  if (v.empty()) return "-";
  double m = 0;
  for (const double x : v) m += x;
  m /= static_cast<double>(v.size());
  if (v.size() == 1) return fixed(m, digits) + " (1 policy)";
  double s = 0;
  for (const double x : v) s += (x - m) * (x - m);
  s = std::sqrt(s / static_cast<double>(v.size() - 1));
  return fixed(m, digits) + " ± " + fixed(s, digits) + " (" + std::to_string(v.size()) + " policies)";
}

}  // namespace

namespace {

PolicyEvaluation evaluation_of(const nlohmann::json& e) {
  PolicyEvaluation p;
  p.episodes = e.at("episodes").get<int>();
  p.falls = e.at("falls").get<int>();
  const nlohmann::json& mean = e.at("mean");
  p.v_base = mean.at("v_base").get<double>();
  if (mean.at("cot").is_number()) p.cot = mean["cot"].get<double>();
  if (mean.contains("cot_sampled") && mean["cot_sampled"].is_number())
    p.cot_sampled = mean["cot_sampled"].get<double>();
  return p;
}

double mean(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m += x;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

// Each weight's policies, in the order of the weight (the seed's three always present).
std::map<double, std::vector<const TrainedPolicy*>> by_weight(const std::vector<TrainedPolicy>& policies) {
  std::map<double, std::vector<const TrainedPolicy*>> w;
  for (const SeedColumn& s : kSeed) w[s.w_e];
  for (const TrainedPolicy& p : policies) w[p.w_e].push_back(&p);
  return w;
}

}  // namespace

TrainedPolicy read_trained_policy(const std::filesystem::path& dir, int min_episodes) {
  const std::filesystem::path id_file = dir / "train.json", eval_file = dir / "eval.json";
  const nlohmann::json id = engine::parse_json_input(engine::read_file(id_file, "--rl"), id_file.string());
  const nlohmann::json ev =
      engine::parse_json_input(engine::read_file(eval_file, "--rl"), eval_file.string());
  if (!id.is_object() || id.value("task", "") != "straight")
    throw engine::ConfigError(id_file.string() + ": task " +
                              (id.is_object() ? id.value("task", std::string("?")) : std::string("?")) +
                              "; Table XI compares trainings of the straight task");
  TrainedPolicy p;
  p.folder = dir.string();
  p.canonical = std::filesystem::weakly_canonical(dir);
  p.algo = id.value("algo", "ppo");
  p.observation = id.value("observation", "");
  p.seed = id.value("seed", std::uint64_t{0});
  if (id.contains("set") && id["set"].contains("w_e")) p.w_e = id["set"]["w_e"].get<double>();
  if (id.contains("set") && id["set"].contains("episode_length"))
    p.episode_length = id["set"]["episode_length"].get<double>();
  p.curves = read_curves(dir / "curves.csv").rows;
  p.env_steps = p.curves.empty() ? 0 : p.curves.back().env_steps;
  try {
    p.deterministic = evaluation_of(ev);
    if (ev.contains("stochastic")) p.stochastic = evaluation_of(ev["stochastic"]);
  } catch (const nlohmann::json::exception& e) {
    throw engine::ConfigError(eval_file.string() + " is no gaitsweep evaluation: " + e.what());
  }
  const int fewest = std::min(p.deterministic.episodes, p.stochastic.episodes);
  if (fewest < min_episodes)
    throw engine::ConfigError(
        eval_file.string() + " holds " + std::to_string(fewest) + " episode(s) of a kind (deterministic " +
        std::to_string(p.deterministic.episodes) + ", stochastic " + std::to_string(p.stochastic.episodes) +
        "); Table XI needs " + std::to_string(min_episodes) + " of each: gaitsweep eval " + dir.string() +
        " --episodes " + std::to_string(min_episodes) + " --json " + eval_file.string());
  return p;
}

void check_energy_cells(const std::vector<TrainedPolicy>& policies) {
  for (std::size_t i = 0; i < policies.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (policies[i].canonical == policies[j].canonical)
        throw engine::ConfigError("--rl " + policies[i].folder + " is given twice (as " + policies[j].folder +
                                  "); each training is one replicate of its cell");
  for (const auto& [weight, list] : by_weight(policies)) {
    if (list.empty()) continue;
    const double w = weight;  // a lambda may not capture a structured binding before C++20 in clang 14
    const TrainedPolicy& a = *list.front();
    for (const TrainedPolicy* b : list) {
      auto differ = [&](const std::string& what, const std::string& x, const std::string& y) {
        if (x != y)
          throw engine::ConfigError("--rl: the trainings of w_e = " + shortest(w) + " differ in " + what +
                                    ": " + a.folder + " has " + x + ", " + b->folder + " has " + y +
                                    "; a cell compares trainings that differ only in their seed");
      };
      differ("algo", a.algo, b->algo);
      differ("observation", a.observation, b->observation);
      differ("episode_length", shortest(a.episode_length), shortest(b->episode_length));
      differ("training length (env steps)", std::to_string(a.env_steps), std::to_string(b->env_steps));
      differ("evaluation episodes", std::to_string(a.deterministic.episodes),
             std::to_string(b->deterministic.episodes));
    }
    // Alike in all but the folder (checked above), and the same seed: a copy of one training.
    for (std::size_t i = 0; i < list.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (list[i]->seed == list[j]->seed)
          throw engine::ConfigError("--rl: " + list[j]->folder + " and " + list[i]->folder +
                                    " are trainings of w_e = " + shortest(w) + " with the same seed " +
                                    std::to_string(list[i]->seed) +
                                    ": a copy of one training, not a second replicate; each training of a "
                                    "cell needs its own seed");
  }
}

std::string energy_table_markdown(const std::vector<TrainedPolicy>& policies) {
  const auto cells = by_weight(policies);
  std::string head = "| | ", rule = "|---|";
  auto over = [](const std::vector<const TrainedPolicy*>& list, auto value) {
    std::vector<double> v;
    for (const TrainedPolicy* p : list)
      if (const std::optional<double> x = value(*p)) v.push_back(*x);
    return v;
  };
  std::vector<std::pair<std::string, std::string>> rows = {
      {"Average speed [m/s], deterministic", ""},
      {"Average speed [m/s], stochastic", ""},
      {"CoT (eq. 32, every 1 ms step), deterministic", ""},
      {"CoT (eq. 32, every 1 ms step), stochastic", ""},
      {"CoT sampled per policy step, deterministic", ""},
      {"CoT sampled per policy step, stochastic", ""},
      {"falls, deterministic episodes", ""},
      {"falls, stochastic episodes", ""},
      {"mean episode reward at 2/3 of the training, % of its last", ""},
      {"trained for [policy steps]", ""}};
  for (const auto& [w, list] : cells) {
    const SeedColumn* seed = nullptr;
    for (const SeedColumn& s : kSeed)
      if (s.w_e == w) seed = &s;
    head += "w_e = " + fixed(w, 3) + " | ";
    rule += "---|";
    const std::string seed_speed = seed ? " — seed " + fixed(seed->speed, 3) : "";
    const std::string seed_cot = seed ? " — seed " + fixed(seed->cot, 3) : "";
    auto det = [](const TrainedPolicy& p) { return &p.deterministic; };
    auto sto = [](const TrainedPolicy& p) { return &p.stochastic; };
    int k = 0;
    for (auto mode : {+det, +sto}) {
      rows[static_cast<std::size_t>(k)].second +=
          spread(over(list, [&](const TrainedPolicy& p) { return std::optional<double>(mode(p)->v_base); }),
                 3) +
          seed_speed + " | ";
      rows[static_cast<std::size_t>(2 + k)].second +=
          spread(over(list, [&](const TrainedPolicy& p) { return mode(p)->cot; }), 3) + seed_cot + " | ";
      rows[static_cast<std::size_t>(4 + k)].second +=
          spread(over(list, [&](const TrainedPolicy& p) { return mode(p)->cot_sampled; }), 3) + seed_cot +
          " | ";
      int falls = 0, episodes = 0;
      for (const TrainedPolicy* p : list) {
        falls += mode(*p)->falls;
        episodes += mode(*p)->episodes;
      }
      rows[static_cast<std::size_t>(6 + k)].second +=
          list.empty() ? "- | " : std::to_string(falls) + " of " + std::to_string(episodes) + " | ";
      ++k;
    }
    rows[8].second += spread(over(list,
                                  [](const TrainedPolicy& p) {
                                    const std::optional<double> r = reward_share_at(p.curves, 2.0 / 3.0);
                                    return r ? std::optional<double>(100.0 * *r) : std::nullopt;
                                  }),
                             1) +
                      " | ";
    rows[9].second += list.empty() ? "- | " : std::to_string(list.front()->env_steps) + " | ";
  }
  std::string table = head + "\n" + rule + "\n";
  for (const auto& [name, cells_text] : rows) table += "| " + name + " | " + cells_text + "\n";
  return "## Table XI: energy consumption of the straight task's policy\n\n"
         "Each trained policy played on held-out episodes (10 s on flat ground unless its training said "
         "otherwise), with its deterministic action and with actions drawn as in training (the seed's "
         "authors played theirs so), each episode measured as a run; a cell is the mean ± sd over the "
         "policies (training seeds) of their means. The seed trained 1.5 million steps per policy and saw "
         "its reward curves plateau by 0.9 M; the reward row says how near each curve was to its end at 2/3 "
         "of the training (the mean over the last 100 episodes then, against the same at the end).\n\n" +
         table;
}

std::string energy_table_csv(const std::vector<TrainedPolicy>& policies) {
  std::string s = "folder,algo,w_e,seed,env_steps,mode,episodes,v_base,cot,cot_sampled,falls\n";
  auto opt = [](const std::optional<double>& v) { return v ? shortest(*v) : std::string(); };
  for (const TrainedPolicy& p : policies)
    for (const auto& [mode, e] :
         {std::pair<const char*, const PolicyEvaluation*>{"deterministic", &p.deterministic},
          {"stochastic", &p.stochastic}})
      s += p.folder + "," + p.algo + "," + shortest(p.w_e) + "," + std::to_string(p.seed) + "," +
           std::to_string(p.env_steps) + "," + mode + "," + std::to_string(e->episodes) + "," +
           shortest(e->v_base) + "," + opt(e->cot) + "," + opt(e->cot_sampled) + "," +
           std::to_string(e->falls) + "\n";
  return s;
}

Figure energy_curves_figure(const std::vector<TrainedPolicy>& policies) {
  Figure f;
  f.title =
      "Learning curves of the straight task per energy weight (mean, and the lowest and highest policy)";
  f.rows = 1;
  f.cols = 2;
  f.width = 1400;
  f.height = 600;
  Panel reward{"mean episode reward", "environment steps", "reward", {}, {}, {}, {}, {}};
  Panel length{"mean episode length", "environment steps", "policy steps", {}, {}, {}, {}, {}};
  const Color colors[] = {Color::blue, Color::orange, Color::green, Color::red, Color::purple, Color::brown};
  int k = 0;
  for (const auto& [w, list] : by_weight(policies)) {
    if (list.empty()) continue;
    const Color c = colors[k++ % 6];
    std::size_t n = list.front()->curves.size();
    for (const TrainedPolicy* p : list) n = std::min(n, p->curves.size());
    for (auto [panel, pick] :
         {std::pair<Panel*, std::optional<double> CurvesRow::*>{&reward, &CurvesRow::reward_mean},
          {&length, &CurvesRow::length_mean}}) {
      Series m{"w_e = " + shortest(w) + " (" + std::to_string(list.size()) + ")", {}, {}, c, false, false};
      Band band{{}, {}, {}, c};
      for (std::size_t i = 0; i < n; ++i) {
        std::vector<double> v;
        for (const TrainedPolicy* p : list)
          if (const std::optional<double>& x = p->curves[i].*pick) v.push_back(*x);
        if (v.empty()) continue;
        const double x = static_cast<double>(list.front()->curves[i].env_steps);
        m.x.push_back(x);
        m.y.push_back(mean(v));
        band.x.push_back(x);
        band.lo.push_back(*std::min_element(v.begin(), v.end()));
        band.hi.push_back(*std::max_element(v.begin(), v.end()));
      }
      panel->series.push_back(m);
      if (list.size() > 1) panel->bands.push_back(band);
    }
  }
  f.panels = {reward, length};
  return f;
}

}  // namespace gaitsweep::reports
