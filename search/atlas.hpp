#pragma once
// The gait atlas: which gait is cheapest at each speed. Per gait, a screen of the space (a fixed design of
// points, each run on a few replicates; a search folder of its own, DIR/screen/) gives each point's mean
// forward speed, cost of transport (eq. 27) and fall rate. The speed axis is cut into bands; in each band the
// screen's cheapest points that kept the fall-rate constraint are the cell's contenders, re-run on fresh
// paired replicates; the cheapest that still keeps the constraint and the band is the cell's choice, and its
// claim is measured on hold-out replicates the choice never saw. Per band the gaits are then ranked by their
// claims. Resumable: every contender's, hold-out's and preset's runs are a line of DIR/cells.jsonl, and a
// killed atlas re-runs at most the lines it was running; its files are those of an uninterrupted run.

#include <atomic>
#include <filesystem>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/records/atlas_cell.hpp"
#include "search/search_spec.hpp"
#include "sim/a1_model.hpp"

namespace gaitsweep::search {

struct AtlasSpec {
  SearchSpec screen;  ///< a fixed design (grid, random, Latin hypercube) of numeric dimensions, no validation
  engine::AtlasSettings settings;
};
/// Throws ConfigError naming the field: an adaptive screen, a validation stage, a dimension of names,
/// band_width <= 0, counts < 1 (fresh and holdout >= 2), max_fall_rate outside [0, 1), confidence outside
/// (0, 1).
void validate(const AtlasSpec& spec);
/// DIR/atlas-spec.json: a resumed atlas must have the same.
[[nodiscard]] nlohmann::json to_json(const AtlasSpec& spec);

/// The band of a mean speed: floor(v / width), or -1 for a speed below 0 (no band: the atlas is forward).
[[nodiscard]] int band_of(double v, double width);

/// A gait's cells from its screened points: per band, the points whose screen fall rate keeps the constraint
/// and that measured a speed, cheapest screen CoT first, at most settings.contenders of them (ties by
/// candidate id). Bands ascending.
[[nodiscard]] std::vector<engine::AtlasCell> screen_cells(const std::string& gait,
                                                          const std::vector<engine::AtlasPoint>& points,
                                                          const engine::AtlasSettings& settings);
/// Sets the cell's choice once every contender has its fresh estimate: the least fresh CoT among those whose
/// fresh fall rate keeps the constraint and whose fresh mean speed lies in the band (none: none_held).
void choose(engine::AtlasCell& cell, const engine::AtlasSettings& settings);
/// Sets the cell's claim and verdict from the chosen point's hold-out.
void judge_claim(engine::AtlasCell& cell, const engine::AtlasEstimate& holdout,
                 const engine::AtlasSettings& settings);
/// With a check backend: sets the cell's check and whether the engines agree (the check keeps the
/// constraint and the band, and the CoT difference's interval holds 0).
void judge_check(engine::AtlasCell& cell, const engine::AtlasEstimate& check,
                 const engine::AtlasSettings& settings);
/// Per band, the gaits whose cell holds, cheapest claim first, and whether the cheapest is separated from
/// the runner-up at settings.confidence (normal interval of the unpaired difference); with a check backend,
/// whether it ranks the same gait cheapest.
[[nodiscard]] std::vector<engine::AtlasBand> compare_bands(const std::vector<engine::AtlasCell>& cells,
                                                           const engine::AtlasSettings& settings);
/// Where the cheapest gait changes between neighbouring bands (bands with no cell between them break the
/// ladder: no switch is claimed across a gap).
[[nodiscard]] std::vector<engine::AtlasSwitch> gait_switches(const std::vector<engine::AtlasBand>& bands,
                                                             const std::vector<engine::AtlasCell>& cells,
                                                             const engine::AtlasSettings& settings);

/// A cells.jsonl line: which stage ran (fresh, holdout, preset, check), for which gait and point, and every
/// run's sample. Checked against the spec field by field on resume.
struct AtlasLine {
  std::string stage;
  std::string gait;
  std::uint64_t candidate = 0;  ///< 0 for a preset
  std::vector<engine::AtlasSample> samples;
};
[[nodiscard]] nlohmann::json to_json(const AtlasLine& line);
/// The lines an earlier invocation finished, keyed "stage|gait|candidate"; a line that is not one of this
/// atlas's is named in `rejected` as "FILE:LINE: why" (its runs run again); a torn last line is dropped.
struct ResumedAtlasLines {
  std::map<std::string, AtlasLine> done;
  std::vector<std::string> rejected;
};
[[nodiscard]] ResumedAtlasLines resumed_atlas_lines(std::string_view text, const AtlasSpec& spec,
                                                    const std::string& file);
[[nodiscard]] std::string line_key(const std::string& stage, const std::string& gait,
                                   std::uint64_t candidate);

struct AtlasOutcome {
  engine::Atlas atlas;
  bool interrupted = false;
  long runs_simulated = 0;  ///< this invocation, screen included
  long lines_resumed = 0;   ///< of cells.jsonl
  std::uint64_t screen_resumed = 0;
  std::vector<std::string> rejected;  ///< lines of either log not counted, "FILE:LINE: why"
};

/// Runs (or resumes) the atlas in `dir` (created; locked while it runs), on `threads` threads (0: every
/// core). Stops between batches when *stop is set (interrupted; resumable). Throws ConfigError for a folder
/// of other settings, naming what differs.
[[nodiscard]] AtlasOutcome run_atlas(const AtlasSpec& spec, const sim::A1Model& model, int threads,
                                     const std::filesystem::path& dir,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace gaitsweep::search
