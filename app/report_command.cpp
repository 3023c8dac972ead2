// gaitsweep report: report.md (outcomes, top runs, sensitivity with plots) for a search folder.

#include <cstdio>
#include <memory>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "engine/json_input.hpp"
#include "engine/records/candidate_table.hpp"
#include "engine/records/results_log.hpp"
#include "reports/html_report.hpp"
#include "reports/search_report.hpp"
#include "reports/validation_summary.hpp"
#include "search/baselines.hpp"
#include "search/record_filter.hpp"
#include "search/search_finished.hpp"
#include "search/search_folder.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::cli {

void add_report_command(CLI::App& app, int& exit_code) {
  struct Options {
    std::string dir;
    std::size_t top = 5;
    std::vector<std::string> baselines;
    std::uint64_t baseline_replicates = 16;
    int threads = 0;
    bool html = false;
  };
  auto o = std::make_shared<Options>();
  CLI::App* cmd =
      app.add_subcommand("report", "Write report.md for a search folder: outcomes, top runs, sensitivity");
  cmd->add_option("dir", o->dir, "a search folder (gaitsweep search --out DIR)")->required();
  cmd->add_option("--top", o->top, "runs listed per gait")
      ->check(count_range(1000000))
      ->capture_default_str();
  cmd->add_option(
      "--baseline", o->baselines,
      "a preset to compare each gait's best candidate with (repeatable): a variant such as hand (each "
      "gait's own: trot/hand, pace/hand, ...) or a preset name; both re-run with fresh replicates under "
      "the search's base");
  cmd->add_option("--baseline-replicates", o->baseline_replicates, "fresh replicates for that comparison")
      ->check(CLI::Range(2, 1000))
      ->capture_default_str();
  cmd->add_option("--threads", o->threads, "worker threads for the comparison (default: all cores)")
      ->check(threads_range());
  cmd->add_flag("--html", o->html,
                "also write DIR/report.html: outcomes, a sortable table, score per dimension, parallel "
                "coordinates, convergence; one self-contained file");
  cmd->callback([o, &exit_code] {
    const std::filesystem::path dir = o->dir;
    if (!std::filesystem::exists(dir / "search.json"))
      throw engine::ConfigError("report: " + o->dir + " has no search.json; is it a search folder?");
    engine::require_output_folder(dir, "dir");
    search::refuse_search_folder_foreign_files(dir);  // no FIFO, device or link among the files it writes
    const search::SearchRecord record = search::read_search_record(dir);
    const search::SearchSpec& spec = record.spec;
    std::vector<reports::ReportAxis> axes;
    for (const search::Dimension& d : spec.dimensions) axes.push_back({d.name, d.values, d.min, d.max});
    reports::SearchReport r = reports::build_search_report(dir / "results.jsonl", spec.gaits, axes, o->top,
                                                           spec.replicates > 1 || spec.adaptive(), spec.score,
                                                           search::record_filter(spec));
    // A report of nothing is an error, not an empty page; what the log holds besides runs is named.
    const std::filesystem::path log = dir / "results.jsonl";
    if (r.scan.torn > 0)
      std::fprintf(stderr, "gaitsweep: ignored %d torn line(s) in %s\n", r.scan.torn, log.c_str());
    for (const std::string& why : r.scan.rejected)
      std::fprintf(stderr, "gaitsweep: not counted: %s\n", why.c_str());
    std::uint64_t runs = 0;
    for (const engine::OutcomeCounts& c : r.outcomes) runs += c.runs;
    if (runs == 0) {
      std::ostringstream why;
      why << "report: " << log.string() << " holds no run of this search (" << r.scan.torn
          << " torn line(s), " << r.scan.rejected.size() << " not counted); run gaitsweep search --out "
          << o->dir << " first";
      throw engine::ConfigError(why.str());
    }
    if (!o->baselines.empty()) {
      const std::vector<std::optional<engine::CandidateRow>> best = engine::best_candidates(
          engine::candidate_table(dir / "results.jsonl", spec.gaits, spec.score, search::record_filter(spec)),
          spec.gaits.size());
      for (const search::Evaluated& e : search::evaluate_against_baselines(
               sim::default_a1_model(), spec, best, o->baselines, o->baseline_replicates, o->threads))
        r.comparison.push_back({e.gait_index, e.label, e.found, e.stats, e.v_base_mean});
      r.comparison_replicates = o->baseline_replicates;
    }
    engine::SearchOutputsSpec outputs = search::outputs_spec(spec);
    // A search stopped before its end (a validation cut short) gets no verdicts; shards run no validation.
    outputs.finished = record.shard != "0/1" || search::search_finished(spec, log);
    r.validation = reports::validation_summaries(log, outputs);
    const std::string title =
        "gaitsweep search report: " + (spec.description.empty() ? dir.filename().string() : spec.description);
    reports::write_search_report(r, dir, title);
    std::printf("wrote %s and %zu plot(s) in %s\n", (dir / "report.md").string().c_str(), axes.size(),
                (dir / "plots").string().c_str());
    if (o->html) {
      reports::HtmlReportSpec h{title,      spec.gaits,
                                {},         spec.replicates > 1 || spec.adaptive(),
                                spec.score, search::record_filter(spec)};
      for (const search::Dimension& d : spec.dimensions) h.dimensions.push_back(d.name);
      h.validation = r.validation;
      const std::size_t rows = reports::write_html_report(dir, h);
      std::printf("wrote %s (%zu rows)\n", (dir / "report.html").string().c_str(), rows);
    }
    exit_code = kExitOk;
  });
}

}  // namespace gaitsweep::cli
