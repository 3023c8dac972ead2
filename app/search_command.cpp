// gaitsweep search: the parallel, resumable, shardable search over a parameter space.

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "app/interrupt.hpp"
#include "engine/config_error.hpp"
#include "engine/enum_names.hpp"
#include "engine/file_io.hpp"
#ifdef GAITSWEEP_HAVE_MPI
#include "engine/mpi/mpi_executor.hpp"
#endif
#include "engine/json_input.hpp"
#include "engine/records/results_log.hpp"
#include "reports/expansion_report.hpp"
#include "reports/front_report.hpp"
#include "reports/search_outputs.hpp"
#include "search/estimate.hpp"
#include "search/expansion.hpp"
#include "search/front.hpp"
#include "search/record_filter.hpp"
#include "search/refine_sampler.hpp"
#include "search/sweep.hpp"

namespace gaitsweep::cli {
namespace {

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
  std::vector<search::BindingBound> bounds;
  for (const std::optional<reports::GaitValidation>& v :
       reports::validation_summaries(out / "results.jsonl", search::outputs_spec(spec)))
    if (v)
      for (const reports::BoundFinding& b : v->bounds)
        bounds.push_back({.dimension = b.dimension, .upper = b.upper});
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

// --dry-run: how many runs, how long, from a calibration of a few runs; nothing is written.
void print_estimate(const SearchOptions& o, const search::SearchSpec& spec, const search::Shard& shard,
                    const sim::A1Model& model) {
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
  else if (spec.multi_objective() && (spec.nsga2 || spec.screen_runs_per_gait())) {
    const std::uint64_t screen = spec.nsga2
                                     ? (spec.nsga2->generations + 1) * spec.nsga2->popsize * spec.replicates
                                     : *spec.screen_runs_per_gait();
    const std::uint64_t front = spec.front.max_points * spec.front.holdout;
    const double steps = search::base_scenario(spec, 0).duration / base_dt(spec);
    const double seconds = static_cast<double>((screen + front) * spec.gaits.size()) * steps /
                           std::max(1.0, e.steps_per_second) / std::max(1, e.threads);
    std::printf(
        "at most %llu runs: the screen's %llu per gait (fewer where a point repeats one already run), then "
        "the "
        "front's validation, at most %llu points x %llu fresh replicates per gait; at most %s on %d threads "
        "(every run its full %.1f s)\n",
        u((screen + front) * spec.gaits.size()), u(screen), u(spec.front.max_points), u(spec.front.holdout),
        duration_text(seconds).c_str(), e.threads, search::base_scenario(spec, 0).duration);
  } else {
    std::printf("an adaptive search: how many runs it makes depends on their results\n");
  }
  if (e.done > 0)
    std::printf("%llu already finished in %s; %llu to go (a run of this command resumes)\n", u(e.done),
                o.out.c_str(), u(e.remaining));
  std::printf(
      "calibration: %zu runs spread over the space, %.0f steps/s per thread on %d threads; %.0f %% fell, "
      "a run lasted %.2f of its %.1f s on average\n",
      e.calibration_runs, e.steps_per_second, e.threads, 100 * e.fall_fraction, e.mean_steps * base_dt(spec),
      e.run_duration);
  if (e.runs) std::printf("estimated time: %s on %d threads\n", duration_text(e.seconds).c_str(), e.threads);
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
    if (spec.validate->budget > 0)
      std::printf(
          "  within a budget: each gait's simulated time in all at most %g whole runs per point it searched "
          "(the race stops doubling before it would pass that)\n",
          spec.validate->budget);
  }
}

// The progress line on stderr: a bar, the rate, the time left and each gait's best so far (a line every 5 s
// when stderr is not a terminal).
class ProgressLine {
 public:
  ProgressLine(const SearchOptions& o, const search::SearchSpec& spec)
      : o_(o), spec_(spec), tty_(::isatty(STDERR_FILENO)), last_line_(std::chrono::steady_clock::now()) {}
  [[nodiscard]] bool tty() const { return tty_; }
  void operator()(const search::SweepProgress& p) {
    const SearchOptions& o = o_;
    const search::SearchSpec& spec = spec_;
    const bool tty = tty_;
    auto& last_line = last_line_;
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
    // A multi-objective search has no single best: its progress line gives none (its fronts follow).
    std::string best;
    for (std::size_t g = 0; g < spec.gaits.size() && !spec.multi_objective(); ++g) {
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
    std::snprintf(line, sizeof line, "[%s%s] %llu/%llu runs  %.1f runs/s  ETA %s%s%s",
                  std::string(filled, '#').c_str(), std::string(width - filled, ' ').c_str(),
                  static_cast<unsigned long long>(p.done), static_cast<unsigned long long>(total), rate,
                  duration_text(eta).c_str(), best.empty() ? "" : "  best:", best.c_str());
    if (tty)
      std::fprintf(stderr, "\r%s\033[K", line);
    else
      std::fprintf(stderr, "%s\n", line);
  }

 private:
  const SearchOptions& o_;
  const search::SearchSpec& spec_;
  bool tty_;
  std::chrono::steady_clock::time_point last_line_;
};

// An interrupted search: what was saved, and how to resume (exit 130).
void print_interrupted(const SearchOptions& o, const search::SweepOutcome& outcome) {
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
}

int execute(const SearchOptions& o, engine::Executor* executor) {
  engine::require_output_folder(o.out, "--out");
  std::string where;
  const search::SearchSpec spec = search::parse_search_spec(load_spec_json(o, where), where);
  const search::Shard shard = search::parse_shard(o.shard);
  const sim::A1Model model = sim::default_a1_model();

  if (o.dry_run) {
    print_estimate(o, spec, shard, model);
    return kExitOk;
  }

  install_interrupt_handlers("stopping once the runs in flight are saved");
  ProgressLine progress(o, spec);
  search::SweepOptions opt;
  opt.out_dir = o.out;
  opt.threads = o.threads;
  opt.continue_runs = !o.no_continue;
  opt.batch_size = o.batch;
  opt.shard = shard;
  opt.stop = &stop_requested();
  opt.on_progress = [&progress](const search::SweepProgress& p) { progress(p); };
  const search::SweepOutcome outcome =
      executor ? search::run_sweep(spec, *executor, opt) : search::run_sweep(model, spec, opt);
  if (progress.tty() && !o.quiet) std::fprintf(stderr, "\n");
  if (outcome.torn_lines > 0 && !o.quiet)
    std::fprintf(stderr, "gaitsweep: ignored %d torn line(s) in the results log\n", outcome.torn_lines);
  for (const std::string& r : outcome.rejected) std::fprintf(stderr, "gaitsweep: ignored %s\n", r.c_str());
  if (outcome.interrupted) {
    print_interrupted(o, outcome);
    return kExitInterrupted;
  }
  if (spec.multi_objective()) return write_front_outputs(o.out, spec, o.quiet);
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

int write_front_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec, bool quiet) {
  std::vector<std::string> rejected;
  const engine::Front front = search::read_front(spec, dir, &rejected);
  for (const std::string& why : rejected) std::fprintf(stderr, "gaitsweep: not counted: %s\n", why.c_str());
  reports::write_front_outputs(dir, front, search::outputs_spec(spec));
  if (!quiet)
    std::printf("%s\nwrote %s (front.csv, front.json, front.png and .svg, and results.csv beside it)\n",
                reports::front_table(front).c_str(), (dir / "front.md").string().c_str());
  return kExitOk;
}

int write_search_outputs(const std::filesystem::path& dir, const search::SearchSpec& spec, bool quiet) {
  const engine::SearchOutputsSpec out = search::outputs_spec(spec);
  const reports::SearchSummary summary = reports::write_search_outputs(dir, out);
  for (const std::string& why : summary.rejected)
    std::fprintf(stderr, "gaitsweep: not counted: %s\n", why.c_str());
  if (!quiet) std::fputs(reports::search_table(summary, dir).c_str(), stdout);
  const std::uint64_t failed = summary.failed();
  if (failed == 0) return kExitOk;
  std::fprintf(stderr,
               "gaitsweep: %llu of %llu runs failed (their simulation blew up; each reason is in "
               "results.jsonl, \"failure\"); the search is complete (exit 1)\n",
               static_cast<unsigned long long>(failed), static_cast<unsigned long long>(summary.runs));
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
