#include "rl/learn/training_setup.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <system_error>

#include <unistd.h>
#include <optional>

#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/run_result_json.hpp"
#include "engine/trace.hpp"
#include "gaits/random.hpp"
#include "rl/a1_env.hpp"
#include "rl/learn/policy.hpp"
#include "rl/learn/training.hpp"

namespace gaitsweep::rl {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s.append(s.empty() ? "" : ", ").append(n);
  return s;
}

double mean_of(const std::vector<double>& v) {
  double m = 0;
  for (const double x : v) m += x;
  return v.empty() ? 0.0 : m / static_cast<double>(v.size());
}

}  // namespace

// "name=value" pairs, each name once; a value is a number or a name (reward_energy=sampled).
std::map<std::string, Setting> parse_settings(const std::vector<std::string>& set) {
  std::map<std::string, Setting> out;
  for (const std::string& s : set) {
    const std::size_t eq = s.find('=');
    std::optional<Setting> v;
    if (eq != std::string::npos && eq > 0 && eq + 1 < s.size()) {
      const std::string text = s.substr(eq + 1);
      const std::optional<nlohmann::json> j = engine::try_parse_json(text);
      if (j && j->is_number())
        v = j->get<double>();
      else if (std::all_of(text.begin(), text.end(),
                           [](char ch) { return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_'; }))
        v = text;
    }
    if (!v) throw engine::ConfigError("--set " + s + ": expected NAME=NUMBER or NAME=WORD");
    if (!out.emplace(s.substr(0, eq), *v).second)
      throw engine::ConfigError("--set " + s.substr(0, eq) + " is given twice");
  }
  return out;
}

nlohmann::json setting_json(const Setting& v) {
  if (const auto* text = std::get_if<std::string>(&v)) return *text;
  return std::get<double>(v);
}

TrainingSetup make_training_setup(const std::string& task, const std::string& algo,
                                  const std::string& observation, const std::string& action,
                                  const std::map<std::string, Setting>& settings) {
  TrainingSetup u;
  u.sac = engine::parse_enum<Algorithm>("algo", algo) == Algorithm::sac;
  const std::vector<std::string> env_names = rl::env_field_names();
  std::map<std::string, Setting> env_settings;
  for (const auto& [name, value] : settings) {
    if (std::find(env_names.begin(), env_names.end(), name) != env_names.end())
      env_settings[name] = value;
    else if (!(u.sac ? rl::set_sac_field(u.sac_config, name, value) : rl::set_ppo_field(u.ppo, name, value)))
      throw engine::ConfigError("--set " + name + " is no field; accepted: " + joined(env_names) + ", " +
                                joined(u.sac ? rl::sac_field_names() : rl::ppo_field_names()));
  }
  u.env = rl::make_env_config(task, observation, action, env_settings);
  rl::validate(u.ppo);
  rl::validate(u.sac_config);
  return u;
}

void require_envs_fit(const TrainingSetup& u, int envs) {
  if (!u.sac && u.ppo.n_steps % envs != 0)
    throw engine::ConfigError("n_steps = " + std::to_string(u.ppo.n_steps) + " is not a multiple of --envs " +
                              std::to_string(envs) +
                              ": n_steps is the samples per update across all environments, each steps "
                              "n_steps / envs; accepted: a multiple of " +
                              std::to_string(envs));
}

TrainingMemory training_memory(const TrainingSetup& u, int envs, long steps) {
  const double d = rl::observation_size(u.env.observation), a = kActionSize;
  TrainingMemory m;
  m.environments = kEnvironmentBytes * envs;
  if (u.sac) {  // float observations, next observations, actions, reward, done; vectors grow up to twice
    const double kept = std::min<double>(u.sac_config.buffer_size, static_cast<double>(steps));
    m.buffer = 2 * kept * (2 * d + a + 2) * sizeof(float);
  } else {  // float tensors of observations, actions, log-probabilities, values, rewards, dones, and the
            // minibatches' copies
    m.buffer = 2 * static_cast<double>(u.ppo.n_steps) * (d + a + 4) * sizeof(float);
  }
  return m;
}

TrainingFolder read_training_folder(const std::filesystem::path& dir) {
  const std::filesystem::path id_file = dir / "train.json";
  engine::require_input_file(id_file, "the training folder's train.json");
  const nlohmann::json id =
      engine::parse_json_input(engine::read_file(id_file, "train.json"), id_file.string());
  // The checkpoint records the train.json it was trained under: an edited one (another task, action,
  // observation, ...) would play the policy in a world it never learned.
  const std::filesystem::path checkpoint = dir / "checkpoint.pt";
  if (std::filesystem::exists(checkpoint) && id.is_object()) {
    nlohmann::json recorded = id;
    recorded.erase("steps");
    const std::string trained = checkpoint_identity(checkpoint);
    if (!trained.empty() && trained != recorded.dump())
      throw engine::ConfigError(
          id_file.string() + " was changed after the training; it says (the checkpoint " +
          checkpoint.string() +
          " was trained with): " + engine::json_difference(recorded, nlohmann::json::parse(trained)));
  }
  if (id.is_object() && id.value("format", std::string()) != kTrainFormat)
    throw engine::ConfigError(
        id_file.string() + " is of format " + id.value("format", std::string("(none)")) +
        "; this gaitsweep reads " + std::string(kTrainFormat) +
        " (gaitsweep-train/1 trained with the energy integrated over every simulation step, n_steps per "
        "environment and 64 x 64 networks): train again into a new folder");
  try {
    std::map<std::string, Setting> settings;
    for (const auto& [k, v] : id.at("set").items()) {
      if (v.is_string())
        settings[k] = v.get<std::string>();
      else
        settings[k] = v.get<double>();
    }
    return {make_training_setup(id.at("task").get<std::string>(), id.at("algo").get<std::string>(),
                                id.at("observation").get<std::string>(), id.at("action").get<std::string>(),
                                settings),
            id.at("seed").get<std::uint64_t>()};
  } catch (const nlohmann::json::exception& e) {
    throw engine::ConfigError(id_file.string() + " is no gaitsweep train.json: " + e.what());
  }
}

namespace {

// The policy of a checkpoint file of a training of this make-up.
Policy load_checkpoint_policy(const TrainingSetup& u, const std::filesystem::path& checkpoint,
                              std::optional<std::uint64_t> noise_seed) {
  engine::require_input_file(checkpoint, "the training's checkpoint", engine::kMaxModelBytes);
  const int observations = rl::observation_size(u.env.observation);
  return u.sac ? load_sac_policy(checkpoint, observations, kActionSize, noise_seed)
               : load_ppo_policy(checkpoint, observations, kActionSize, noise_seed);
}

// A private copy of a checkpoint, read by every episode of an evaluation and removed after it: a training
// running beside may replace checkpoint.pt (by a rename) between two loads, and an evaluation plays one
// policy.
class CheckpointSnapshot {
 public:
  explicit CheckpointSnapshot(const std::filesystem::path& checkpoint) {
    engine::require_input_file(checkpoint, "the training's checkpoint", engine::kMaxModelBytes);
    path_ = std::filesystem::temp_directory_path() /
            ("gaitsweep-eval-" + std::to_string(::getpid()) + "-" +
             std::to_string(reinterpret_cast<std::uintptr_t>(this)) + ".pt");
    std::error_code ec;
    std::filesystem::copy_file(checkpoint, path_, std::filesystem::copy_options::overwrite_existing, ec);
    if (ec)
      throw engine::ConfigError("cannot copy " + checkpoint.string() + " to " + path_.string() + ": " +
                                ec.message());
  }
  ~CheckpointSnapshot() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  CheckpointSnapshot(const CheckpointSnapshot&) = delete;
  CheckpointSnapshot& operator=(const CheckpointSnapshot&) = delete;
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace

Policy load_folder_policy(const TrainingSetup& u, const std::filesystem::path& dir,
                          std::optional<std::uint64_t> noise_seed) {
  return load_checkpoint_policy(u, dir / "checkpoint.pt", noise_seed);
}

namespace {

// Episodes of one mode (deterministic or stochastic actions), from the same episode seeds: the means, the
// falls and every episode.
nlohmann::json play_mode(const TrainingSetup& u, const std::filesystem::path& checkpoint, std::uint64_t seed,
                         int episodes, bool stochastic, const std::string& trace_path, int trace_every) {
  const sim::A1Model model = sim::default_a1_model();
  rl::A1Env env(model, u.env);
  const rl::Policy deterministic = stochastic ? rl::Policy() : load_checkpoint_policy(u, checkpoint, {});
  nlohmann::json out, each = nlohmann::json::array();
  std::vector<double> reward, length, v_base, cot, cot_sampled;
  std::map<std::string, std::vector<double>> terms;
  int falls = 0;
  for (int k = 0; k < episodes; ++k) {
    const std::uint64_t episode_seed = gaits::derive_seed(seed, 0xE7A1 + static_cast<std::uint64_t>(k));
    std::optional<engine::OutputFile> trace_out;
    std::unique_ptr<engine::TraceWriter> trace;
    if (k == 0 && !trace_path.empty()) {  // the first episode, as gaitsweep run --trace writes a run
      trace_out.emplace(trace_path);
      trace = std::make_unique<engine::TraceWriter>(trace_out->stream(), trace_every);
    }
    const rl::Policy policy =
        stochastic
            ? load_checkpoint_policy(u, checkpoint, gaits::derive_seed(episode_seed, kActionNoiseStream))
            : deterministic;
    const rl::PlayedEpisode e = rl::play_episode(policy, env, episode_seed, trace.get());
    if (trace_out) trace_out->commit();
    nlohmann::json j;
    j["episode_seed"] = episode_seed;
    j["reward"] = e.end.reward;
    j["length"] = e.end.length;
    j["fell"] = e.end.fell;
    if (e.end.failure) j["failure"] = *e.end.failure;
    for (const auto& [name, v] : e.terms) {
      j["terms"][name] = v;
      terms[name].push_back(v);
    }
    j["run"] = engine::to_json(e.end.metrics);
    // Eq. 32 with the energy as the seed's authors' logger sampled it (once per policy step).
    if (e.end.metrics.cot && e.end.metrics.energy > 0) {
      const double c = *e.end.metrics.cot * env.sampled_energy() / e.end.metrics.energy;
      j["cot_sampled"] = c;
      cot_sampled.push_back(c);
    }
    each.push_back(j);
    reward.push_back(e.end.reward);
    length.push_back(static_cast<double>(e.end.length));
    v_base.push_back(e.end.metrics.v_base);
    if (e.end.metrics.cot) cot.push_back(*e.end.metrics.cot);
    falls += e.end.fell ? 1 : 0;
  }
  out["episodes"] = episodes;
  out["falls"] = falls;
  out["mean"]["reward"] = mean_of(reward);
  out["mean"]["length"] = mean_of(length);
  out["mean"]["v_base"] = mean_of(v_base);
  out["mean"]["cot"] = cot.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean_of(cot));
  out["mean"]["cot_sampled"] =
      cot_sampled.empty() ? nlohmann::json(nullptr) : nlohmann::json(mean_of(cot_sampled));
  for (const auto& [name, v] : terms) out["mean"]["terms"][name] = mean_of(v);
  out["per_episode"] = each;
  return out;
}

}  // namespace

nlohmann::json evaluate_policy(const TrainingSetup& u, const std::filesystem::path& dir, std::uint64_t seed,
                               int episodes, const std::string& trace_path, int trace_every) {
  const CheckpointSnapshot checkpoint(dir / "checkpoint.pt");
  nlohmann::json out = play_mode(u, checkpoint.path(), seed, episodes, false, trace_path, trace_every);
  out["stochastic"] = play_mode(u, checkpoint.path(), seed, episodes, true, "", 1);
  out["checkpoint_iteration"] = checkpoint_iteration(checkpoint.path());
  return out;
}

void print_evaluation(const nlohmann::json& e, std::FILE* out) {
  auto line = [out](const char* mode, const nlohmann::json& x) {
    const nlohmann::json& m = x["mean"];
    auto num = [](const nlohmann::json& v) {
      return v.is_null() ? std::string("-") : std::to_string(v.get<double>());
    };
    std::fprintf(
        out,
        "%s, %d episode(s): mean reward %.3f over %.1f steps, %d fell, v_base %.3f m/s, CoT %s (sampled per "
        "policy step: %s)\n",
        mode, x["episodes"].get<int>(), m["reward"].get<double>(), m["length"].get<double>(),
        x["falls"].get<int>(), m["v_base"].get<double>(), num(m["cot"]).c_str(),
        num(m.value("cot_sampled", nlohmann::json())).c_str());
  };
  if (e.contains("checkpoint_iteration"))
    std::fprintf(out, "the policy of iteration %ld (checkpoint.pt when the evaluation began)\n",
                 e["checkpoint_iteration"].get<long>());
  line("deterministic", e);
  if (e.contains("stochastic")) line("stochastic", e["stochastic"]);
}

}  // namespace gaitsweep::rl
