// End-to-end tests of gaitsweep train: the folder it leaves, exact resume after kill -9, thread-count
// independence, bad input. Small trainings (episodes of 0.5 s, iterations of 2 x 128 steps) that take
// about a second each.

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <thread>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "gaits/random.hpp"
#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using gaitsweep::testing::slurp;

struct Outcome {
  int code = -1;
  std::string out, err;
};

fs::path work_dir() {
  return gaitsweep::testing::scratch_dir("train");
}

Outcome gaitsweep(const std::string& args) {
  const fs::path out = work_dir() / "stdout.txt", err = work_dir() / "stderr.txt";
  const std::string cmd =
      std::string(GAITSWEEP_BIN) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(out), slurp(err)};
}

const std::vector<std::string> kSmall = {"--steps",
                                         "4096",
                                         "--envs",
                                         "2",
                                         "--set",
                                         "n_steps=256",
                                         "--set",
                                         "batch_size=64",
                                         "--set",
                                         "n_epochs=2",
                                         "--set",
                                         "episode_length=0.5",
                                         "--checkpoint-every",
                                         "2",
                                         "--quiet"};

std::string small_args(const fs::path& out) {
  std::string s = "train --out " + out.string();
  for (const std::string& a : kSmall) s += " " + a;
  return s;
}

long rows(const fs::path& curves) {
  if (!fs::exists(curves)) return 0;
  const std::string t = slurp(curves);
  return std::max(0L, static_cast<long>(std::count(t.begin(), t.end(), '\n')) - 1);
}

// Waits until curves.csv has `n` rows, at most a minute and only while the child runs: a test never hangs.
// The child is then frozen at once (SIGSTOP), so that the moment a test kills it is counted from there, not
// from whenever this poll got the processor back.
bool wait_for_rows(pid_t child, const fs::path& dir, long n) {
  for (int i = 0; i < 30000; ++i) {
    if (rows(dir / "curves.csv") >= n) {
      ::kill(child, SIGSTOP);
      return true;
    }
    int status = 0;
    if (::waitpid(child, &status, WNOHANG) == child) return rows(dir / "curves.csv") >= n;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// The folder of a training: its identity, a checkpoint, one curves row per iteration with the steps and
// episodes they count, the figures, and the trained policy's episode measured as a run.
TEST(Train, TheFolderHoldsCurvesFiguresAndTheEvaluatedPolicy) {
  const fs::path dir = work_dir() / "whole";
  fs::remove_all(dir);
  const Outcome o = gaitsweep(small_args(dir) + " --threads 2");
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("trained 16 iterations (4096 steps)"), std::string::npos) << o.out;
  const nlohmann::json id = nlohmann::json::parse(slurp(dir / "train.json"));
  EXPECT_EQ(id["task"], "straight");
  EXPECT_EQ(id["observation"], "base37");
  EXPECT_EQ(id["steps"], 4096);
  EXPECT_TRUE(fs::file_size(dir / "checkpoint.pt") > 1000);
  std::istringstream curves(slurp(dir / "curves.csv"));
  std::string line;
  std::getline(curves, line);
  EXPECT_EQ(line.rfind("iteration,env_steps,episodes,reward_mean,length_mean,", 0), 0u);
  long it = 0, episodes = 0;
  while (std::getline(curves, line)) {
    ++it;
    long i = 0, steps = 0, e = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%ld,%ld,%ld,", &i, &steps, &e), 3) << line;
    EXPECT_EQ(i, it);
    EXPECT_EQ(steps, 256 * it);  // 2 environments x 128 steps per iteration
    // Episodes of at most 50 steps: 256 steps end at least 4 of them (checkpoints cut the rest).
    EXPECT_GE(e, episodes + (it % 2 == 0 ? 2 : 4)) << line;
    episodes = e;
  }
  EXPECT_EQ(it, 16);
  for (const char* f : {"curves.png", "curves.svg"}) EXPECT_GT(fs::file_size(dir / f), 1000u) << f;
  const nlohmann::json eval = nlohmann::json::parse(slurp(dir / "eval.json"));
  // Ten held-out episodes with the deterministic action, the same ten with actions drawn as in training.
  ASSERT_EQ(eval["episodes"], 10);
  ASSERT_EQ(eval["stochastic"]["episodes"], 10);
  EXPECT_EQ(eval["checkpoint_iteration"], 16);  // the final policy, the one both modes played
  EXPECT_NE(o.out.find("the policy of iteration 16"), std::string::npos) << o.out;
  for (const nlohmann::json* mode : {&eval, &eval["stochastic"]}) {
    int falls = 0;
    for (const auto& ep : (*mode)["per_episode"]) falls += ep["fell"].get<bool>() ? 1 : 0;
    EXPECT_EQ((*mode)["falls"].get<int>(), falls);
  }
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(eval["per_episode"][k]["episode_seed"], eval["stochastic"]["per_episode"][k]["episode_seed"]);
  EXPECT_NE(eval["mean"]["reward"], eval["stochastic"]["mean"]["reward"]);
  const nlohmann::json& e = eval["per_episode"][0];
  const long length = e["length"].get<long>();
  EXPECT_GE(length, 1);
  EXPECT_LE(length, 50);
  EXPECT_EQ(e["fell"].get<bool>(), length < 50);
  // The episode measured as a run: 10 simulation steps of 1 ms per policy step.
  EXPECT_NEAR(e["run"]["t_end"].get<double>(), 0.01 * static_cast<double>(length), 1e-9);
  // The CoT with the power sampled once per policy step estimates the integrated one.
  if (e["run"]["cot"].is_number()) {
    const double ratio = e["cot_sampled"].get<double>() / e["run"]["cot"].get<double>();
    EXPECT_GT(ratio, 0.2);
    EXPECT_LT(ratio, 5.0);
  }
  // The reward is eq. 31 of its terms: 2 r_b + 0.008 r_e + 10 r_f.
  const nlohmann::json& t = e["terms"];
  EXPECT_NEAR(e["reward"].get<double>(),
              2 * t["r_b"].get<double>() + 0.008 * t["r_e"].get<double>() + 10 * t["r_f"].get<double>(),
              1e-9);
  EXPECT_LT(t["r_e"].get<double>(), 0.0);
  EXPECT_EQ(t["r_f"].get<double>(), length < 50 ? -1.0 : 0.0);
}

// Killed with SIGKILL at random moments (before, at and between checkpoints), the same command resumes from
// the last checkpoint and ends with the same curves and the same trained policy as the uninterrupted run.
TEST(Train, KilledAtRandomMomentsItResumesToTheSameCurvesAndPolicy) {
  const fs::path whole = work_dir() / "reference";
  fs::remove_all(whole);
  ASSERT_EQ(gaitsweep(small_args(whole)).code, 0);
  const std::string curves = slurp(whole / "curves.csv");
  const std::string eval = slurp(whole / "eval.json");
  gaitsweep::gaits::SplitMix64 rng(26);  // fixed: a failing kill moment replays
  int cut_short = 0;
  for (int attempt = 0; attempt < 3; ++attempt) {
    const fs::path dir = work_dir() / ("killed" + std::to_string(attempt));
    fs::remove_all(dir);
    std::vector<std::string> args = {GAITSWEEP_BIN, "train", "--out", dir.string(), "--threads", "2"};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    const pid_t pid = ::fork();
    if (pid == 0) {
      std::vector<char*> argv;
      for (std::string& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(GAITSWEEP_BIN, argv.data());
      ::_exit(127);
    }
    const long after = 1 + static_cast<long>(rng.uniform(0, 12));
    EXPECT_TRUE(wait_for_rows(pid, dir, after))
        << "attempt " << attempt << ": no row " << after << " in a minute";
    ::kill(pid, SIGCONT);  // then up to 30 ms of its work: before, in or after a checkpoint's write
    std::this_thread::sleep_for(std::chrono::microseconds(static_cast<int>(rng.uniform(0, 30000))));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
    cut_short += rows(dir / "curves.csv") < 16 ? 1 : 0;
    const Outcome resumed = gaitsweep(small_args(dir));
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(slurp(dir / "curves.csv"), curves) << "attempt " << attempt << " killed after " << after;
    EXPECT_EQ(slurp(dir / "eval.json"), eval) << "attempt " << attempt;
  }
  EXPECT_EQ(cut_short, 3) << "a kill landed after the training had finished";
}

// Starts `gaitsweep train ARGS` with its standard error in `err`; returns the child.
pid_t start_training(std::vector<std::string> args, const fs::path& err) {
  args.insert(args.begin(), {GAITSWEEP_BIN, "train"});
  const pid_t pid = ::fork();
  if (pid == 0) {
    if (!std::freopen(err.c_str(), "w", stderr)) ::_exit(126);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(GAITSWEEP_BIN, argv.data());
    ::_exit(127);
  }
  return pid;
}

// SIGINT (or SIGTERM) stops a training after the iteration running, with exit 130 and a message naming the
// iteration it stopped after and the one its checkpoint holds; the checkpoint is left as it was, so the same
// command resumes to the uninterrupted training's curves and policy.
TEST(Train, SigintStopsAfterTheIterationAndTheResumeIsTheUninterruptedTraining) {
  const fs::path whole = work_dir() / "reference_sigint";
  fs::remove_all(whole);
  ASSERT_EQ(gaitsweep(small_args(whole)).code, 0);
  for (const int sig : {SIGINT, SIGTERM}) {
    const fs::path dir = work_dir() / ("signalled" + std::to_string(sig)),
                   err = work_dir() / "signal_err.txt";
    fs::remove_all(dir);
    std::vector<std::string> args = {"--out", dir.string()};
    args.insert(args.end(), kSmall.begin(), kSmall.end());
    const pid_t pid = start_training(args, err);
    ASSERT_TRUE(wait_for_rows(pid, dir, 3)) << "no third iteration in a minute";
    ::kill(pid, sig);  // pending while frozen, delivered as it resumes
    ::kill(pid, SIGCONT);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << slurp(err);
    EXPECT_EQ(WEXITSTATUS(status), 130) << slurp(err);
    const long done = rows(dir / "curves.csv");
    const std::string text = slurp(err);
    EXPECT_NE(text.find("stopping after the iteration running (again to stop at once)"), std::string::npos)
        << text;
    EXPECT_NE(text.find("interrupted after iteration " + std::to_string(done) + " of 16"), std::string::npos)
        << text;
    EXPECT_NE(text.find("checkpoint.pt holds iteration " + std::to_string(done / 2 * 2)), std::string::npos)
        << text;
    EXPECT_NE(text.find("Run the same command again to resume"), std::string::npos) << text;
    EXPECT_LT(done, 16);
    const Outcome resumed = gaitsweep(small_args(dir));
    ASSERT_EQ(resumed.code, 0) << resumed.err;
    EXPECT_EQ(slurp(dir / "curves.csv"), slurp(whole / "curves.csv"));
    EXPECT_EQ(slurp(dir / "eval.json"), slurp(whole / "eval.json"));
  }
}

// A second SIGINT does not wait for the iteration: it ends the process as the signal's default does.
TEST(Train, ASecondSigintStopsAtOnce) {
  const fs::path dir = work_dir() / "twice", err = work_dir() / "twice_err.txt";
  fs::remove_all(dir);
  // Iterations of 4 096 steps (half a second or more each), so the second signal lands inside the first's.
  const pid_t pid = start_training({"--out", dir.string(), "--steps", "32768", "--envs", "2", "--set",
                                    "n_steps=4096", "--set", "episode_length=0.5", "--quiet"},
                                   err);
  ASSERT_TRUE(wait_for_rows(pid, dir, 1)) << "no first iteration in a minute";
  ::kill(pid, SIGINT);
  ::kill(pid, SIGCONT);
  bool told = false;
  for (int i = 0; i < 5000 && !told; ++i) {
    told = slurp(err).find("again to stop at once") != std::string::npos;
    if (!told) std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_TRUE(told) << slurp(err);
  ::kill(pid, SIGINT);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGINT)
      << (WIFEXITED(status) ? "exited " + std::to_string(WEXITSTATUS(status)) : "") << slurp(err);
  EXPECT_EQ(rows(dir / "curves.csv"), 1);  // the second iteration never finished
}

TEST(Train, TheThreadCountChangesNothing) {
  const fs::path one = work_dir() / "one", two = work_dir() / "two";
  fs::remove_all(one);
  fs::remove_all(two);
  ASSERT_EQ(gaitsweep(small_args(one) + " --threads 1 --task rough").code, 0);
  ASSERT_EQ(gaitsweep(small_args(two) + " --threads 2 --task rough").code, 0);
  EXPECT_EQ(slurp(one / "curves.csv"), slurp(two / "curves.csv"));
  EXPECT_EQ(slurp(one / "eval.json"), slurp(two / "eval.json"));
  // The checkpoints too, byte for byte: Adam's state is written by parameter index, not tensor address.
  EXPECT_EQ(slurp(one / "checkpoint.pt"), slurp(two / "checkpoint.pt"));
  EXPECT_EQ(nlohmann::json::parse(slurp(one / "train.json"))["observation"], "full73");
}

// SAC, the seed's other learner: its checkpoints hold the replay buffer, so a training killed with SIGKILL
// resumes to the same curves and policy; one thread or two make no difference.
TEST(Train, SacResumesExactlyWhateverTheThreadCount) {
  const std::string sac =
      " --algo sac --steps 1200 --envs 2 --set iteration_steps=50 --set batch_size=32 "
      "--set hidden_units=64 --set episode_length=0.5 --set learning_starts=100 "
      "--checkpoint-every 3 --quiet";
  const fs::path whole = work_dir() / "sac_reference";
  fs::remove_all(whole);
  const Outcome o = gaitsweep("train --out " + whole.string() + sac + " --threads 1");
  ASSERT_EQ(o.code, 0) << o.err;
  const std::string curves = slurp(whole / "curves.csv");
  EXPECT_EQ(
      curves.rfind("iteration,env_steps,episodes,reward_mean,length_mean,actor_loss,critic_loss,ent_coef,"
                   "entropy\n",
                   0),
      0u);
  EXPECT_EQ(rows(whole / "curves.csv"), 12);
  const fs::path dir = work_dir() / "sac_killed";
  fs::remove_all(dir);
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string cmd =
        std::string(GAITSWEEP_BIN) + " train --out " + dir.string() + sac + " --threads 2";
    ::execl("/bin/sh", "sh", "-c", ("exec " + cmd).c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  EXPECT_TRUE(wait_for_rows(pid, dir, 4)) << "no 4th row in a minute";
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_LT(rows(dir / "curves.csv"), 12);
  const Outcome resumed = gaitsweep("train --out " + dir.string() + sac + " --threads 2");
  ASSERT_EQ(resumed.code, 0) << resumed.err;
  EXPECT_EQ(slurp(dir / "curves.csv"), curves);
  EXPECT_EQ(slurp(dir / "eval.json"), slurp(whole / "eval.json"));
  EXPECT_EQ(slurp(dir / "checkpoint.pt"), slurp(whole / "checkpoint.pt"));  // replay buffer, moments and all
}

// gaitsweep eval plays a trained policy over several episodes, writes their means and a trace that
// gaitsweep plot reads; gaitsweep tables --rl lays the policies beside the seed's Table XI.
TEST(Train, EvalPlaysThePolicyAndTablesLayItBesideTheSeed) {
  const fs::path dir = work_dir() / "for_eval";
  fs::remove_all(dir);
  ASSERT_EQ(gaitsweep(small_args(dir) + " --set w_e=0.032 --eval-episodes 2").code, 0);
  const fs::path json = dir / "eval.json", trace = work_dir() / "eval_trace.csv";
  // Two episodes of each kind are too few for Table XI, and it says how to evaluate again.
  const Outcome few = gaitsweep("tables --rl " + dir.string() + " --out " + (work_dir() / "few").string());
  EXPECT_EQ(few.code, 2);
  EXPECT_NE(few.err.find("holds 2 episode(s) of a kind"), std::string::npos) << few.err;
  EXPECT_NE(few.err.find("gaitsweep eval " + dir.string() + " --episodes 10 --json"), std::string::npos)
      << few.err;
  // More episodes than training's own evaluation, into the file tables --rl reads.
  const Outcome o = gaitsweep("eval " + dir.string() + " --episodes 10 --json " + json.string() +
                              " --trace " + trace.string());
  ASSERT_EQ(o.code, 0) << o.err;
  EXPECT_NE(o.out.find("stochastic, 10 episode(s)"), std::string::npos) << o.out;
  const nlohmann::json e = nlohmann::json::parse(slurp(json));
  ASSERT_EQ(e["per_episode"].size(), 10u);
  double v = 0;
  std::set<std::uint64_t> seeds;
  for (const auto& ep : e["per_episode"]) {
    v += ep["run"]["v_base"].get<double>() / 10;
    seeds.insert(ep["episode_seed"].get<std::uint64_t>());
  }
  EXPECT_NEAR(e["mean"]["v_base"].get<double>(), v, 1e-12);
  EXPECT_EQ(seeds.size(), 10u);
  const std::string t = slurp(trace);
  EXPECT_EQ(t.rfind("t,", 0), 0u);
  const long lines = static_cast<long>(std::count(t.begin(), t.end(), '\n'));
  EXPECT_EQ(lines - 1, 10 * e["per_episode"][0]["length"].get<long>());  // every 1 ms step of the episode
  // A policy is a controller of its own: no CPG in its trace, no gait's synchrony scored (eq. 16-17).
  const std::string header = t.substr(0, t.find('\n'));
  EXPECT_EQ(header.find("theta_FR"), std::string::npos) << header;
  EXPECT_EQ(header.find("r_FR"), std::string::npos) << header;
  for (const auto& ep : e["per_episode"]) EXPECT_EQ(ep["run"]["o_fb"].get<double>(), 0.0);
  EXPECT_EQ(gaitsweep("plot " + trace.string() + " --out " + (work_dir() / "eval_plots").string()).code, 0);

  // A second seed of the same cell: the table gives the mean +- sd over the two policies' means.
  const fs::path dir2 = work_dir() / "for_eval_2";
  fs::remove_all(dir2);
  ASSERT_EQ(gaitsweep(small_args(dir2) + " --set w_e=0.032 --seed 7").code, 0);
  const nlohmann::json e2 = nlohmann::json::parse(slurp(dir2 / "eval.json"));
  const fs::path tables_dir = work_dir() / "tables";
  const Outcome tables =
      gaitsweep("tables --rl " + dir.string() + " " + dir2.string() + " --out " + tables_dir.string());
  ASSERT_EQ(tables.code, 0) << tables.err;
  const std::string md = slurp(tables_dir / "table_xi.md");
  for (const char* mode : {"", "stochastic"}) {
    const double a = (*mode ? e[mode] : e)["mean"]["v_base"].get<double>();
    const double b = (*mode ? e2[mode] : e2)["mean"]["v_base"].get<double>();
    const double m = (a + b) / 2, sd = std::abs(a - b) / std::sqrt(2.0);
    char expect[96];
    std::snprintf(expect, sizeof expect, "%.3f ± %.3f (2 policies) — seed 4.610", m, sd);
    EXPECT_NE(md.find(expect), std::string::npos) << expect << "\n" << md;
  }
  EXPECT_NE(md.find("| Average speed [m/s], stochastic |"), std::string::npos) << md;
  EXPECT_NE(md.find("| CoT sampled per policy step, deterministic |"), std::string::npos) << md;
  const std::string csv = slurp(tables_dir / "table_xi.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 5);  // header + 2 folders x 2 modes
  EXPECT_GT(fs::file_size(tables_dir / "rl_curves.png"), 1000u);

  // The same folder twice, and a cell whose trainings differ in more than the seed, are refused.
  const Outcome twice = gaitsweep("tables --rl " + dir.string() + " " + (dir / ".").string() + " --out " +
                                  (work_dir() / "twice").string());
  EXPECT_EQ(twice.code, 2);
  EXPECT_NE(twice.err.find("is given twice"), std::string::npos) << twice.err;
  const fs::path longer = work_dir() / "for_eval_longer";
  fs::remove_all(longer);
  std::string args = small_args(longer);
  args.replace(args.find("episode_length=0.5"), 18, "episode_length=0.4");
  ASSERT_EQ(gaitsweep(args + " --set w_e=0.032").code, 0);
  const Outcome mixed = gaitsweep("tables --rl " + dir.string() + " " + longer.string() + " --out " +
                                  (work_dir() / "mixed").string());
  EXPECT_EQ(mixed.code, 2);
  EXPECT_NE(mixed.err.find("the trainings of w_e = 0.032 differ in episode_length"), std::string::npos)
      << mixed.err;
  EXPECT_EQ(gaitsweep("eval " + (work_dir() / "nothing").string()).code, 2);
}

// Settings under which PPO's update blows up (a step size of 1 with the gradient clip lifted: the
// actions' standard deviation reaches 1e27 and the KL estimate inf within 30 iterations) end the training
// with exit 1, naming the iteration and the quantity; curves.csv never holds a non-number.
TEST(Train, ADivergingTrainingEndsWithExit1NamingTheIterationAndTheQuantity) {
  const fs::path dir = work_dir() / "diverges";
  fs::remove_all(dir);
  std::string args = small_args(dir);
  args.replace(args.find("--steps 4096"), 12, "--steps 8192");
  const Outcome o = gaitsweep(args + " --set learning_rate=1 --set max_grad_norm=1000000");
  EXPECT_EQ(o.code, 1) << o.err;
  EXPECT_NE(o.err.find("the training diverged at iteration "), std::string::npos) << o.err;
  EXPECT_TRUE(o.err.find(" = inf") != std::string::npos || o.err.find(" = nan") != std::string::npos)
      << o.err;
  const std::string curves = fs::exists(dir / "curves.csv") ? slurp(dir / "curves.csv") : "";
  EXPECT_EQ(curves.find("inf"), std::string::npos);
  EXPECT_EQ(curves.find("nan"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir / "eval.json"));
}

TEST(Train, BadInputIsNamedWithExitCode2) {
  const fs::path dir = work_dir() / "bad";
  fs::remove_all(dir);
  struct Case {
    std::string args, expect;
  };
  const Case cases[] = {
      {"--task fly", "task = 'fly' is unknown; accepted: straight, rough"},
      {"--algo ddpg", "algo = 'ddpg' is unknown; accepted: ppo, sac"},
      {"--algo sac --set n_epochs=3", "--set n_epochs is no field; accepted: w_b"},
      {"--algo sac --set tau=2", "sac: tau = 2 is out of range; expected 0 <= tau <= 1"},
      {"--set w_q=1", "--set w_q is no field; accepted: w_b, w_e"},
      {"--set w_e=-1", "env: w_e = -1 is out of range; expected 0 <= w_e <= 1e+06"},
      {"--set gamma=2", "ppo: gamma = 2 is out of range; expected 0 <= gamma <= 1"},
      {"--set n_steps=1.5",
       "ppo: n_steps = 1.5 is out of range; expected 1 <= n_steps <= 1.07374e+09, a whole number"},
      {"--set n_steps=4095",
       "n_steps = 4095 is not a multiple of --envs 4: n_steps is the samples per update across all "
       "environments"},
      {"--set reward_energy=joules",
       "env: reward_energy = 'joules' is not accepted; accepted: sampled | integral"},
      {"--set reward_energy=2", "env: reward_energy = 2 is not accepted; accepted: sampled | integral"},
      {"--set net=wide", "ppo: net = 'wide' is not accepted; accepted: shared | separate"},
      {"--set w_e", "--set w_e: expected NAME=NUMBER"},
      {"--observation pixels", "observation = 'pixels' is unknown; accepted: joints28, base37, full73"},
      {"--action torque", "action = 'torque' is unknown; accepted: cartesian, joint"},
      {"--set friction_min=2 --set friction_max=1", "friction_min = 2 exceeds friction_max = 1"},
  };
  for (const Case& c : cases) {
    const Outcome o = gaitsweep("train --steps 256 --out " + dir.string() + " " + c.args);
    EXPECT_EQ(o.code, 2) << c.args;
    EXPECT_NE(o.err.find(c.expect), std::string::npos) << c.args << ": " << o.err;
  }
  EXPECT_EQ(gaitsweep("train --steps -5 --out " + dir.string()).code, 2);
  // A folder holds one training: other options into it are refused, naming the file.
  ASSERT_EQ(gaitsweep(small_args(dir) + " --no-eval").code, 0);
  const Outcome other = gaitsweep(small_args(dir) + " --seed 3");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("train.json holds another training"), std::string::npos) << other.err;
}

}  // namespace

namespace {

// Issue 26, class 1: a training folder's own files are never written through a symbolic link.
TEST(Train, LinksInTheFolderAreRefusedAndTheirTargetsKept) {
  const fs::path dir = work_dir() / "links";
  fs::remove_all(dir);
  fs::create_directories(dir / "out");
  std::ofstream(dir / "victim.pt") << "the owner's checkpoint";
  fs::create_symlink(dir / "victim.pt", dir / "out" / "checkpoint.pt");
  const Outcome o = gaitsweep("train --steps 64 --out " + (dir / "out").string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find((dir / "out" / "checkpoint.pt").string() + " is a symbolic link"), std::string::npos)
      << o.err;
  EXPECT_EQ(slurp(dir / "victim.pt"), "the owner's checkpoint");
  EXPECT_FALSE(fs::exists(dir / "out" / "train.json"));
}

// Issue 26, class 3: a training into a search folder is refused, naming what the folder holds.
TEST(Train, ASearchFolderIsNotATrainingFolder) {
  const fs::path dir = work_dir() / "a_search";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "results.jsonl") << "";
  const Outcome o = gaitsweep("train --steps 64 --out " + dir.string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("holds a search"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir / "train.json"));
}

// Issue 26, class 4: a training that cannot fit the machine is refused before it allocates anything, with
// what it would hold (1024 worlds of 7.5 MB and a rollout of 2^27 samples of 37-D observations: ~65 GB).
TEST(Train, ATrainingBeyondTheMachinesMemoryIsRefusedBeforeItStarts) {
  const fs::path dir = work_dir() / "huge";
  fs::remove_all(dir);
  const Outcome o = gaitsweep("train --steps 64 --envs 1024 --set n_steps=134217728 --out " + dir.string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("--envs 1024: the training would hold about 64.6 GB"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("1024 environments x 7.5 MB = 7.7 GB, and the rollout buffer 56.9 GB"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("more than 80 % of this machine's"), std::string::npos) << o.err;
  EXPECT_FALSE(fs::exists(dir));
}

// Issue 26, class 5: a checkpoint carries the train.json it was trained under. eval refuses a train.json
// edited since (here the action space: the policy would act in a space it never learned), naming the field;
// a resume refuses a checkpoint of another training (another observation size: before, a raw LibTorch
// error with its backtrace).
TEST(Train, ACheckpointBelongsToItsTrainingAndSaysSo) {
  const fs::path a = work_dir() / "belongs_a", b = work_dir() / "belongs_b";
  fs::remove_all(a);
  fs::remove_all(b);
  ASSERT_EQ(gaitsweep(small_args(a) + " --no-eval").code, 0);
  ASSERT_EQ(gaitsweep("eval " + a.string() + " --episodes 1").code, 0);
  {  // --json -: standard output is the JSON alone, the summary on standard error
    const Outcome piped = gaitsweep("eval " + a.string() + " --episodes 1 --json -");
    ASSERT_EQ(piped.code, 0) << piped.err;
    EXPECT_TRUE(nlohmann::json::parse(piped.out).contains("mean")) << piped.out;
    EXPECT_NE(piped.err.find("episode(s): mean reward"), std::string::npos) << piped.err;
  }
  std::string id = slurp(a / "train.json");
  const std::size_t at = id.find("\"cartesian\"");
  ASSERT_NE(at, std::string::npos) << id;
  std::ofstream(a / "train.json") << id.replace(at, 11, "\"joint\"");
  Outcome o = gaitsweep("eval " + a.string() + " --episodes 1");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("train.json was changed after the training"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("action \"joint\" (\"cartesian\")"), std::string::npos) << o.err;

  ASSERT_EQ(gaitsweep(small_args(b) + " --observation full73 --no-eval").code, 0);
  fs::copy_file(a / "checkpoint.pt", b / "checkpoint.pt", fs::copy_options::overwrite_existing);
  o = gaitsweep(small_args(b) + " --observation full73 --no-eval");
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("belongs to another training"), std::string::npos) << o.err;
  EXPECT_NE(o.err.find("observation \"full73\" (\"base37\")"), std::string::npos) << o.err;
  EXPECT_EQ(o.err.find("Exception raised from"), std::string::npos) << o.err;  // no LibTorch backtrace
}

// Issue 26, class 5: on resume, curves.csv must hold every iteration up to the checkpoint; cut short, only
// its header, or deleted, it is named (the rows cannot be recomputed), where the resumed training used to
// leave a hole in its curves without a word. Restored, the training resumes.
TEST(Train, CurvesThatLostIterationsAreNamedOnResume) {
  const fs::path dir = work_dir() / "curves_lost";
  fs::remove_all(dir);
  ASSERT_EQ(gaitsweep(small_args(dir) + " --no-eval").code, 0);
  const std::string whole = slurp(dir / "curves.csv");
  ASSERT_EQ(rows(dir / "curves.csv"), 16);
  std::string more = small_args(dir) + " --no-eval";  // twice the steps: the training resumes
  more.replace(more.find("--steps 4096"), 12, "--steps 8192");
  const std::string header = whole.substr(0, whole.find('\n') + 1);
  struct Case {
    std::string text, expect;
  };
  const Case cases[] = {
      {whole.substr(0, whole.size() / 2), "holds "},  // cut mid-line: the torn row and the rest are gone
      {header, "holds 0 of the 16 iterations"},
      {"", "is missing"},
  };
  for (const Case& c : cases) {
    if (c.expect == "is missing")
      fs::remove(dir / "curves.csv");
    else
      std::ofstream(dir / "curves.csv", std::ios::binary) << c.text;
    const Outcome o = gaitsweep(more);
    EXPECT_EQ(o.code, 2) << c.expect << ": " << o.err;
    EXPECT_NE(o.err.find("curves.csv " + c.expect), std::string::npos) << o.err;
    EXPECT_NE(o.err.find("the checkpoint is at iteration 16"), std::string::npos) << o.err;
  }
  std::ofstream(dir / "curves.csv", std::ios::binary) << whole;
  ASSERT_EQ(gaitsweep(more).code, 0);
  EXPECT_EQ(rows(dir / "curves.csv"), 32);
}

// Issue 26, class 5: a train.json that is no object is named, not a raw JSON type error.
TEST(Train, ATrainJsonThatIsNoObjectIsNamed) {
  const fs::path dir = work_dir() / "array_id";
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "train.json") << "[]";
  const Outcome o = gaitsweep("train --steps 64 --out " + dir.string());
  EXPECT_EQ(o.code, 2) << o.err;
  EXPECT_NE(o.err.find("train.json is no gaitsweep train.json (array, not an object)"), std::string::npos)
      << o.err;
  EXPECT_EQ(slurp(dir / "train.json"), "[]");
}

// A folder of the earlier format (energy integrated, n_steps per environment, 64 x 64 networks) is not
// played as if it were of today's: eval names the format and what to do; train refuses to resume into it.
TEST(Train, AFolderOfTheEarlierFormatIsNamed) {
  const fs::path dir = work_dir() / "format_1";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string old_id =
      R"({"action":"cartesian","algo":"ppo","checkpoint_every":10,"envs":4,"format":"gaitsweep-train/1",)"
      R"("observation":"joints28","seed":1,"set":{},"steps":4096,"task":"straight"})";
  std::ofstream(dir / "train.json") << old_id;
  const Outcome e = gaitsweep("eval " + dir.string());
  EXPECT_EQ(e.code, 2) << e.err;
  EXPECT_NE(e.err.find("is of format gaitsweep-train/1; this gaitsweep reads gaitsweep-train/2"),
            std::string::npos)
      << e.err;
  EXPECT_NE(e.err.find("train again into a new folder"), std::string::npos) << e.err;
  const Outcome t = gaitsweep("train --steps 4096 --out " + dir.string());
  EXPECT_EQ(t.code, 2) << t.err;
  EXPECT_NE(t.err.find("holds another training"), std::string::npos) << t.err;
  EXPECT_EQ(slurp(dir / "train.json"), old_id);
}

}  // namespace
