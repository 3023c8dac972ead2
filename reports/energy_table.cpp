#include "reports/energy_table.hpp"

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

TrainedPolicy read_trained_policy(const std::filesystem::path& dir) {
  const std::filesystem::path id_file = dir / "train.json", eval_file = dir / "eval.json";
  const nlohmann::json id = engine::parse_json_input(engine::read_file(id_file, "--rl"), id_file.string());
  const nlohmann::json ev =
      engine::parse_json_input(engine::read_file(eval_file, "--rl"), eval_file.string());
  if (id.value("task", "") != "straight")
    throw engine::ConfigError(id_file.string() + ": task " + id.value("task", "?") +
                              "; Table XI compares trainings of the straight task");
  TrainedPolicy p;
  p.folder = dir.string();
  p.algo = id.value("algo", "ppo");
  p.seed = id.value("seed", std::uint64_t{0});
  if (id.contains("set") && id["set"].contains("w_e")) p.w_e = id["set"]["w_e"].get<double>();
  const Curves c = read_curves(dir / "curves.csv");
  p.env_steps = c.rows.empty() ? 0 : c.rows.back().env_steps;
  try {
    const nlohmann::json& mean = ev.at("mean");
    if (mean.at("cot").is_number()) p.cot = mean["cot"].get<double>();
    p.v_base = mean.at("v_base").get<double>();
    p.fell = ev.at("falls").get<int>() > 0;
  } catch (const nlohmann::json::exception& e) {
    throw engine::ConfigError(eval_file.string() + " is no gaitsweep evaluation: " + e.what());
  }
  return p;
}

std::string energy_table_markdown(const std::vector<TrainedPolicy>& policies) {
  std::map<double, std::vector<const TrainedPolicy*>> by_weight;
  for (const SeedColumn& s : kSeed) by_weight[s.w_e];
  for (const TrainedPolicy& p : policies) by_weight[p.w_e].push_back(&p);
  std::string head = "| | ", rule = "|---|", cot = "| CoT per timestep (eq. 32) | ",
              speed = "| Average speed [m/s] | ", falls = "| fell in the evaluation episode | ",
              steps = "| trained for [policy steps] | ";
  for (const auto& [w, list] : by_weight) {
    std::vector<double> c, v;
    long fell = 0, min_steps = 0, max_steps = 0;
    for (const TrainedPolicy* p : list) {
      if (p->cot) c.push_back(*p->cot);
      v.push_back(p->v_base);
      fell += p->fell ? 1 : 0;
      min_steps = min_steps == 0 ? p->env_steps : std::min(min_steps, p->env_steps);
      max_steps = std::max(max_steps, p->env_steps);
    }
    const SeedColumn* seed = nullptr;
    for (const SeedColumn& s : kSeed)
      if (s.w_e == w) seed = &s;
    head += "w_e = " + fixed(w, 3) + " | ";
    rule += "---|";
    cot += spread(c, 3) + (seed ? " — seed " + fixed(seed->cot, 3) : "") + " | ";
    speed += spread(v, 3) + (seed ? " — seed " + fixed(seed->speed, 3) : "") + " | ";
    falls += list.empty() ? "- | " : std::to_string(fell) + " of " + std::to_string(list.size()) + " | ";
    steps += list.empty()
                 ? "- | "
                 : (min_steps == max_steps ? std::to_string(min_steps)
                                           : std::to_string(min_steps) + " .. " + std::to_string(max_steps)) +
                       " | ";
  }
  return "## Table XI: energy consumption of the straight task's policy\n\n"
         "Each trained policy's deterministic episode (10 s on flat ground), measured as a run; several "
         "seeds "
         "per weight give mean ± sd. The seed trained 1.5 million steps per policy.\n\n" +
         head + "\n" + rule + "\n" + cot + "\n" + speed + "\n" + falls + "\n" + steps + "\n";
}

std::string energy_table_csv(const std::vector<TrainedPolicy>& policies) {
  std::string s = "folder,algo,w_e,seed,env_steps,cot,v_base,fell\n";
  for (const TrainedPolicy& p : policies)
    s.append(p.folder)
        .append(",")
        .append(p.algo)
        .append(",")
        .append(shortest(p.w_e))
        .append(",")
        .append(std::to_string(p.seed))
        .append(",")
        .append(std::to_string(p.env_steps))
        .append(",")
        .append(p.cot ? shortest(*p.cot) : "")
        .append(",")
        .append(shortest(p.v_base))
        .append(",")
        .append(p.fell ? "1" : "0")
        .append("\n");
  return s;
}

}  // namespace gaitsweep::reports
