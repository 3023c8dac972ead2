// gaitsweep search: the parallel, resumable, shardable search over a parameter space.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "engine/cli/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#ifdef GAITSWEEP_HAVE_MPI
#include "engine/mpi/mpi_executor.hpp"
#endif
#include "engine/json_input.hpp"
#include "engine/records/results_log.hpp"
#include "reports/expansion_report.hpp"
#include "reports/search_outputs.hpp"
#include "search/estimate.hpp"
#include "search/expansion.hpp"
#include "search/record_filter.hpp"
#include "search/refine_sampler.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::cli {
namespace {

// The one piece of process-wide state: a signal handler can only reach a static flag.
std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}
extern "C" void on_signal(int) {
  stop_requested().store(true);
}

struct SearchOptions {
  std::string spec_file;
  std::string preset;
  std::string out;
  int threads = 0;
  std::string sampler;
  std::uint64_t trials = 0;
  std::string shard = "0/1";
  bool dry_run = false;
  bool no_continue = false;
  bool quiet = false;
  std::size_t batch = 0;
  bool mpi = false;
  bool no_validate = false;
};

std::string duration_text(double seconds) {
  char buf[64];
  if (seconds < 90)
    std::snprintf(buf, sizeof buf, "%.0fs", seconds);
  else if (seconds < 5400)
    std::snprintf(buf, sizeof buf, "%.0fm%02.0fs", std::floor(seconds / 60), std::fmod(seconds, 60));
  else
    std::snprintf(buf, sizeof buf, "%.1fh", seconds / 3600);
  return buf;
}

nlohmann::json load_spec_json(const SearchOptions& o, std::string& where) {
  nlohmann::json j;
  if (!o.spec_file.empty()) {
    where = o.spec_file;
    j = engine::parse_json_input(engine::read_file(o.spec_file, "--spec"), o.spec_file);
  } else {
    where = "preset " + o.preset;
    j = search::search_preset(o.preset);
  }
  if (!o.sampler.empty()) j["sampler"] = o.sampler;
  if (o.trials > 0) j["trials"] = o.trials;
  if (o.no_validate) j["validate"] = false;
  return j;
}

double base_dt(const search::SearchSpec& spec) {
  return search::base_scenario(spec, 0).dt;
}

int execute(const SearchOptions& o, engine::Executor* executor = nullptr);

#ifdef GAITSWEEP_HAVE_MPI
// Under mpirun or srun: rank 0 runs the search with every other rank as its workers; they print nothing.
int execute_mpi(const SearchOptions& o) {
  const engine::mpi::Session session;
  const sim::A1Model model = sim::default_a1_model();
  if (session.rank() != 0) {
    // Ctrl-C reaches every rank; a worker finishes its chunk and waits for rank 0's stop instead of dying.
    std::signal(SIGINT, SIG_IGN);
    std::signal(SIGTERM, SIG_IGN);
    engine::mpi::serve(session, model, o.threads);
    return kExitOk;
  }
  engine::mpi::MpiExecutor executor(session, model, o.threads);
  const int code = execute(o, &executor);
  if (!o.quiet)
    std::fprintf(
        stderr, "gaitsweep: MPI: %d worker rank(s), %d threads; %llu runs in %llu messages (%.2f per run)\n",
        session.size() - 1, executor.workers(), static_cast<unsigned long long>(executor.traffic().runs),
        static_cast<unsigned long long>(executor.traffic().messages),
        executor.traffic().runs ? static_cast<double>(executor.traffic().messages) / executor.traffic().runs
                                : 0.0);
  return code;
}
#endif

// "expand": the bounds the validated answers lie on, the search again in ranges grown past them (in
// OUT/expand, resumable like any search), and the two answers compared on paired replicates.
int run_expansion(const SearchOptions& o, const search::SearchSpec& spec, search::SweepOptions opt,
                  engine::Executor* executor, const sim::A1Model& model) {
  const std::filesystem::path out = o.out;
  const nlohmann::json summary =
      nlohmann::json::parse(engine::read_file(out / "summary.json", "summary.json"));
  std::vector<search::BindingBound> bounds;
  for (const nlohmann::json& g : summary["by_gait"])
    if (g.contains("validation") && g["validation"].is_object())
      for (const nlohmann::json& b : g["validation"]["bounds"])
        bounds.push_back({.dimension = b["dimension"].get<std::string>(), .upper = b["side"] == "upper"});
  if (bounds.empty()) {
    if (!o.quiet) std::printf("\nexpand: no answer lies on a bound of its range; nothing to grow\n");
    return kExitOk;
  }
  const search::Expansion e = search::expanded_spec(spec, bounds);
  if (!o.quiet) {
    std::printf("\nexpand: the ranges grown past the bounds the answers lie on:\n");
    for (const std::string& m : e.moves) std::printf("  %s\n", m.c_str());
  }
  if (!e.spec) return kExitOk;
  const search::SearchSpec grown = search::parse_search_spec(*e.spec, "the expanded search");
  opt.out_dir = out / "expand";
  const search::SweepOutcome outcome =
      executor ? search::run_sweep(grown, *executor, opt) : search::run_sweep(model, grown, opt);
  if (outcome.interrupted) {
    std::fprintf(stderr,
                 "gaitsweep: interrupted in the expanded search; every finished run is saved in %s.\n"
                 "Run the same command again to resume.\n",
                 opt.out_dir.c_str());
    return kExitInterrupted;
  }
  const int code = write_search_outputs(opt.out_dir, grown, o.quiet);
  const std::vector<reports::ExpansionRow> rows =
      reports::compare_expansion(out / "results.jsonl", search::outputs_spec(spec),
                                 opt.out_dir / "results.jsonl", search::outputs_spec(grown));
  engine::write_file(out / "expansion.json", reports::to_json(rows).dump(1) + '\n');
  engine::write_file(out / "expansion.md", reports::expansion_markdown(rows));
  if (!o.quiet) {
    std::printf("\nthe best inside the original ranges against the best of the grown ones (paired):\n");
    for (const reports::ExpansionRow& r : rows)
      std::printf(
          "%-18s inside %.1f, grown %.1f (%s); difference %.1f +- %.1f [%.1f, %.1f] on %zu %s "
          "replicates: %s\n",
          r.gait.c_str(), r.inside.mean, r.grown.mean, r.outside ? "outside the ranges" : "inside them",
          r.difference.mean, r.difference.std_error, r.difference.low, r.difference.high, r.difference.n,
          r.replicates.c_str(), r.verdict.c_str());
    std::printf("wrote %s and %s\n", (out / "expansion.json").string().c_str(),
                (out / "expansion.md").string().c_str());
  }
  return code;
}

int execute(const SearchOptions& o, engine::Executor* executor) {
  engine::require_output_folder(o.out, "--out");
  std::string where;
  const search::SearchSpec spec = search::parse_search_spec(load_spec_json(o, where), where);
  const search::Shard shard = search::parse_shard(o.shard);
  const sim::A1Model model = sim::default_a1_model();

  if (o.dry_run) {
    const search::SearchEstimate e = search::estimate_search(model, spec, shard, o.out, o.threads);
    auto u = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
    if (e.runs)
      std::printf("%llu runs (%llu per gait x %zu gaits, shard %s)\n", u(*e.runs), u(e.per_gait.value_or(0)),
                  spec.gaits.size(), shard.to_string().c_str());
    else if (spec.refine && spec.screen_runs_per_gait() && !spec.race)
      std::printf(
          "%llu runs of the screen (%llu per gait x %zu gaits), then the refinement: at most %llu more\n",
          u(*spec.screen_runs_per_gait() * spec.gaits.size()), u(*spec.screen_runs_per_gait()),
          spec.gaits.size(), u(search::refine_runs_at_most(spec) * spec.gaits.size()));
    else
      std::printf("an adaptive search: how many runs it makes depends on their results\n");
    if (e.done > 0)
      std::printf("%llu already finished in %s; %llu to go (a run of this command resumes)\n", u(e.done),
                  o.out.c_str(), u(e.remaining));
    std::printf(
        "calibration: %zu runs spread over the space, %.0f steps/s per thread on %d threads; %.0f %% fell, "
        "a run lasted %.2f of its %.1f s on average\n",
        e.calibration_runs, e.steps_per_second, e.threads, 100 * e.fall_fraction,
        e.mean_steps * base_dt(spec), e.run_duration);
    if (e.runs)
      std::printf("estimated time: %s on %d threads\n", duration_text(e.seconds).c_str(), e.threads);
    if (spec.validate && shard.count == 1) {
      const std::uint64_t most = spec.gaits.size() * (spec.validate->top + 1) * spec.validate->max_replicates;
      // Full-length runs at the base's duration: an upper bound.
      const double steps = search::base_scenario(spec, 0).duration / base_dt(spec);
      const double seconds =
          static_cast<double>(most) * steps / std::max(1.0, e.steps_per_second) / std::max(1, e.threads);
      std::printf(
          "then the validation stage: %llu to %llu runs on fresh replicates (the %llu best per gait and the "
          "incumbent, %llu to %llu replicates each), at most %s\n",
          u(spec.gaits.size() * (spec.validate->top + 1) * spec.validate->replicates), u(most),
          u(spec.validate->top), u(spec.validate->replicates), u(spec.validate->max_replicates),
          duration_text(seconds).c_str());
    }
    return kExitOk;
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  const bool tty = ::isatty(STDERR_FILENO);
  auto last_line = std::chrono::steady_clock::now();
  search::SweepOptions opt;
  opt.out_dir = o.out;
  opt.threads = o.threads;
  opt.continue_runs = !o.no_continue;
  opt.batch_size = o.batch;
  opt.shard = shard;
  opt.stop = &stop_requested();
  opt.on_progress = [&](const search::SweepProgress& p) {
    if (o.quiet) return;
    const auto now = std::chrono::steady_clock::now();
    if (!tty && now - last_line < std::chrono::seconds(5) && p.done < p.total.value_or(p.done + 1)) return;
    last_line = now;
    const double rate = p.elapsed > 0 ? p.ran / p.elapsed : 0;
    if (p.total && p.done > *p.total) {  // the search is done; the validation stage runs
      char line[160];
      std::snprintf(line, sizeof line, "validating: %llu runs on fresh replicates after the search's %llu",
                    static_cast<unsigned long long>(p.done - *p.total),
                    static_cast<unsigned long long>(*p.total));
      if (tty)
        std::fprintf(stderr, "\r%s\033[K", line);
      else
        std::fprintf(stderr, "%s\n", line);
      return;
    }
    const std::uint64_t total = p.total.value_or(p.done);
    const double eta = rate > 0 && total > p.done ? (total - p.done) / rate : 0;
    std::string best;
    for (std::size_t g = 0; g < spec.gaits.size(); ++g) {
      char buf[96];
      if (p.best[g])
        std::snprintf(buf, sizeof buf, " %s %.1f", spec.gaits[g].c_str(), *p.best[g]);
      else
        std::snprintf(buf, sizeof buf, " %s -", spec.gaits[g].c_str());
      best += buf;
    }
    const int width = 24;
    const int filled = total ? static_cast<int>(width * std::min(p.done, total) / total) : width;
    char line[512];
    std::snprintf(line, sizeof line, "[%s%s] %llu/%llu runs  %.1f runs/s  ETA %s  best:%s",
                  std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                  static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(total), rate,
                  duration_text(eta).c_str(), best.c_str());
    if (tty)
      std::fprintf(stderr, "\r%s\033[K", line);
    else
      std::fprintf(stderr, "%s\n", line);
  };
  const search::SweepOutcome outcome =
      executor ? search::run_sweep(spec, *executor, opt) : search::run_sweep(model, spec, opt);
  if (tty && !o.quiet) std::fprintf(stderr, "\n");
  if (outcome.torn_lines > 0 && !o.quiet)
    std::fprintf(stderr, "gaitsweep: ignored %d torn line(s) in the results log\n", outcome.torn_lines);
  for (const std::string& r : outcome.rejected) std::fprintf(stderr, "gaitsweep: ignored %s\n", r.c_str());
  if (outcome.interrupted) {
    const std::uint64_t done = outcome.progress.done, total = outcome.progress.total.value_or(done);
    if (done > total)  // the search's runs are done; the validation's were being run
      std::fprintf(stderr,
                   "gaitsweep: interrupted in the validation stage, after the search's %llu runs and %llu on "
                   "fresh replicates; every finished run is saved in %s.\nRun the same command again to "
                   "resume.\n",
                   static_cast<unsigned long long>(total), static_cast<unsigned long long>(done - total),
                   o.out.c_str());
    else
      std::fprintf(stderr,
                   "gaitsweep: interrupted after %llu of %llu runs; every finished run is saved in %s.\n"
                   "Run the same command again to resume.\n",
                   static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                   o.out.c_str());
    return kExitInterrupted;
  }
  int code = write_search_outputs(o.out, spec, o.quiet);
  if (spec.expand && shard.count == 1 && spec.validate) {
    const int grown = run_expansion(o, spec, opt, executor, model);
    if (grown != kExitOk) return grown;
  }
  const search::SweepProgress& p = outcome.progress;
  if (!o.quiet && spec.halving && p.ran > 0)
    std::printf(
        "\nsimulated %.1f s of A1 time; survivors continued %.1f s from their previous rung's runs instead "
        "of "
        "simulating them again (%.1f %% fewer)\n",
        p.simulated, p.continued, 100 * p.continued / std::max(1e-9, p.simulated + p.continued));
  return code;
}

}  // namespace

namespace {

std::string interval_text(const nlohmann::json& j) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.1f +- %.1f [%.1f, %.1f]", j["mean"].get<double>(),
                j["std_error"].get<double>(), j["ci"][0].get<double>(), j["ci"][1].get<double>());
  return buf;
}

// The validation stage's verdict per gait, under the search's table.
void print_validation(const nlohmann::json& summary) {
  bool header = false;
  for (const nlohmann::json& g : summary["by_gait"]) {
    if (!g.contains("validation") || g["validation"].is_null()) continue;
    const nlohmann::json& v = g["validation"];
    const nlohmann::json& r = v["recommended"];
    if (!header)
      std::printf(
          "\nvalidated on fresh replicates (CPG starts no search run used), mean +- std. error "
          "[%.0f %% interval]:\n",
          100 * v["confidence"].get<double>());
    header = true;
    std::string searched;
    if (!r["search"].is_null()) {
      char buf[96];
      std::snprintf(buf, sizeof buf, "; search-time score %.1f on %llu run(s)",
                    r["search"]["score"].get<double>(),
                    static_cast<unsigned long long>(r["search"]["runs"].get<std::uint64_t>()));
      searched = buf;
    }
    std::printf("%-18s %s: %s, validated on %llu fresh replicates%s\n", g["gait"].get<std::string>().c_str(),
                r["label"].get<std::string>().c_str(), interval_text(r).c_str(),
                static_cast<unsigned long long>(r["runs"].get<std::uint64_t>()), searched.c_str());
    if (!v["incumbent"].is_null() && !r["incumbent"].get<bool>())
      std::printf("%-18s   vs %s: %s on %llu; paired difference %s on %llu\n", "",
                  v["incumbent"]["label"].get<std::string>().c_str(), interval_text(v["incumbent"]).c_str(),
                  static_cast<unsigned long long>(v["incumbent"]["runs"].get<std::uint64_t>()),
                  interval_text(v["difference"]).c_str(),
                  static_cast<unsigned long long>(v["difference"]["runs"].get<std::uint64_t>()));
    std::string others;
    for (const nlohmann::json& i : v["indistinguishable"])
      others += (others.empty() ? "" : ", ") + i["label"].get<std::string>();
    std::printf("%-18s   %s; indistinguishable from it: %s\n", "", v["verdict"].get<std::string>().c_str(),
                others.empty() ? "none" : others.c_str());
    if (v.contains("holdout") && !v["holdout"].is_null()) {
      std::printf("%-18s   claimed on %llu hold-out replicates the choice did not see: %s", "",
                  static_cast<unsigned long long>(v["holdout"]["runs"].get<std::uint64_t>()),
                  interval_text(v["holdout"]).c_str());
      if (!v["holdout_difference"].is_null())
        std::printf("; paired difference to the incumbent %s",
                    interval_text(v["holdout_difference"]).c_str());
      std::printf("\n");
    }
    if (v.contains("runner_up") && !v["runner_up"].is_null()) {
      const nlohmann::json& u = v["runner_up"];
      std::printf("%-18s   undecided against %s: estimated difference %s", "",
                  u["label"].get<std::string>().c_str(), interval_text(u["difference"]).c_str());
      if (!u["replicates_to_decide"].is_null())
        std::printf("; about %llu replicates would separate them",
                    static_cast<unsigned long long>(u["replicates_to_decide"].get<std::uint64_t>()));
      std::printf("\n");
    }
    if (v.contains("bounds"))
      for (const nlohmann::json& b : v["bounds"])
        std::printf("%-18s   %s\n", "", b["text"].get<std::string>().c_str());
  }
}

// The table of the search's outcome on stdout.
void print_search_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec,
                          const engine::SearchOutputsSpec& out, const nlohmann::json& summary) {
  std::printf("%llu runs in %s\n", static_cast<unsigned long long>(summary["runs"].get<std::uint64_t>()),
              dir.string().c_str());
  auto point_text = [](const nlohmann::json& point) {
    std::string text;
    for (const auto& [k, v] : point.items()) text += (text.empty() ? "" : " ") + k + "=" + v.dump();
    return text;
  };
  if (out.replicated) {
    std::printf("%-18s %6s %10s %20s %6s %9s  best candidate (by %s of its replicates)\n", "gait", "runs",
                "candidates", "score +- std. error", "reps", "fell",
                std::string(engine::name_of(spec.score)).c_str());
    for (const nlohmann::json& g : summary["by_gait"]) {
      const nlohmann::json& b = g["best_candidate"];
      if (b.is_null()) {
        std::printf("%-18s %6llu  (no run)\n", g["gait"].get<std::string>().c_str(),
                    static_cast<unsigned long long>(g["runs"].get<std::uint64_t>()));
        continue;
      }
      char score[48];
      std::snprintf(score, sizeof score, "%.2f +- %.2f", b["score"].get<double>(),
                    b["std_error"].get<double>());
      std::printf("%-18s %6llu %10llu %20s %6llu %8.0f%%  %s\n", g["gait"].get<std::string>().c_str(),
                  static_cast<unsigned long long>(g["runs"].get<std::uint64_t>()),
                  static_cast<unsigned long long>(g["candidates"].get<std::uint64_t>()), score,
                  static_cast<unsigned long long>(b["runs"].get<std::uint64_t>()),
                  100 * b["fall_rate"].get<double>(), point_text(b["point"]).c_str());
    }
    print_validation(summary);
    std::printf("wrote %s, %s, %s, %s\n", (dir / "results.jsonl").string().c_str(),
                (dir / "results.csv").string().c_str(), (dir / "candidates.csv").string().c_str(),
                (dir / "summary.json").string().c_str());
    return;
  }
  std::printf("%-18s %6s %8s %6s %6s %10s %8s %7s  best parameters\n", "gait", "runs", "finished", "fallen",
              "failed", "objective", "v_base", "CoT");
  for (const nlohmann::json& g : summary["by_gait"]) {
    const nlohmann::json& b = g["best"];
    std::printf(
        "%-18s %6llu %8llu %6llu %6llu %10.2f %8.3f %7s  %s\n", g["gait"].get<std::string>().c_str(),
        static_cast<unsigned long long>(g["runs"].get<std::uint64_t>()),
        static_cast<unsigned long long>(g["finished"].get<std::uint64_t>()),
        static_cast<unsigned long long>(g["fallen"].get<std::uint64_t>()),
        static_cast<unsigned long long>(g["failed"].get<std::uint64_t>()),
        b.is_null() ? 0.0 : b["objective"].get<double>(), b.is_null() ? 0.0 : b["v_base"].get<double>(),
        b.is_null() || b["cot"].is_null() ? "-" : std::to_string(b["cot"].get<double>()).substr(0, 5).c_str(),
        b.is_null() ? "" : point_text(b["point"]).c_str());
  }
  print_validation(summary);
  std::printf("wrote %s, %s, %s\n", (dir / "results.jsonl").string().c_str(),
              (dir / "results.csv").string().c_str(), (dir / "summary.json").string().c_str());
}

}  // namespace

int write_search_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec, bool quiet) {
  const engine::SearchOutputsSpec out = search::outputs_spec(spec);
  const nlohmann::json summary = reports::write_search_outputs(dir, out);
  if (summary.contains("rejected"))
    for (const nlohmann::json& why : summary["rejected"])
      std::fprintf(stderr, "gaitsweep: not counted: %s\n", why.get<std::string>().c_str());
  if (!quiet) print_search_outputs(dir, spec, out, summary);
  std::uint64_t failed = 0;
  for (const nlohmann::json& g : summary["by_gait"]) failed += g["failed"].get<std::uint64_t>();
  if (failed == 0) return kExitOk;
  std::fprintf(stderr,
               "gaitsweep: %llu of %llu runs failed (their simulation blew up; each reason is in "
               "results.jsonl, \"failure\"); the search is complete (exit 1)\n",
               static_cast<unsigned long long>(failed),
               static_cast<unsigned long long>(summary["runs"].get<std::uint64_t>()));
  return kExitFailure;
}

void add_search_command(CLI::App& app, int& exit_code) {
  auto o = std::make_shared<SearchOptions>();
  CLI::App* cmd =
      app.add_subcommand("search", "Run a parameter search over every core, resumable and shardable");
  auto* spec = cmd->add_option("--spec", o->spec_file, "search specification (JSON)");
  std::string presets;
  for (const std::string& n : search::search_preset_names()) presets += (presets.empty() ? "" : ", ") + n;
  auto* preset = cmd->add_option("--preset", o->preset, "a shipped specification: " + presets);
  spec->excludes(preset);
  cmd->add_option("--out", o->out, "output folder; running again on it resumes")->required();
  cmd->add_option("--threads", o->threads, "worker threads (default: all cores; results do not depend on it)")
      ->check(threads_range());
  cmd->add_option("--sampler", o->sampler,
                  engine::accepted_names<search::SamplerKind>(" | ") + " (default: the specification's)")
      ->check(CLI::IsMember(engine::name_list<search::SamplerKind>()));
  cmd->add_option("--trials", o->trials, "random and lhs samplers: points per gait")
      ->check(count_range(static_cast<long long>(search::kMaxSearchRuns)));
  cmd->add_option("--shard", o->shard, "take shard i of N (i/N), or auto from a Slurm job array")
      ->capture_default_str();
  cmd->add_flag("--no-validate", o->no_validate,
                "skip the closing validation on fresh replicates (the answer is then the search-time best, "
                "with the winner's curse of picking the best of many noisy scores); give it again to resume");
  cmd->add_flag("--dry-run", o->dry_run, "print the number of runs and an estimated time, then stop");
  cmd->add_flag("--no-continue", o->no_continue,
                "re-simulate successive halving's survivors from t = 0 instead of continuing their previous "
                "rung's run (the same results; for comparison)");
  cmd->add_flag("--quiet", o->quiet, "no progress output");
  cmd->add_option("--batch", o->batch,
                  "runs dispatched together; results are synced to disk after each batch "
                  "(default: 32 per thread; results do not depend on it)")
      ->check(count_range(1LL << 20));
  cmd->add_flag("--mpi", o->mpi,
                "run under mpirun or srun: rank 0 logs, every other rank runs (each with --threads threads)");
  cmd->callback([o, &exit_code] {
    if (o->spec_file.empty() && o->preset.empty())
      throw engine::ConfigError("search: give --spec FILE or --preset NAME");
    if (o->mpi) {
#ifdef GAITSWEEP_HAVE_MPI
      exit_code = execute_mpi(*o);
      return;
#else
      throw engine::ConfigError(
          "--mpi: this gaitsweep was built without MPI (apt-get install libopenmpi-dev, rebuild)");
#endif
    }
    exit_code = execute(*o);
  });
}

}  // namespace gaitsweep::cli
