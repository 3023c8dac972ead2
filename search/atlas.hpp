#pragma once
// The gait atlas: which gait is cheapest at each speed. Per gait, a screen of the space (a fixed design of
// points, each run on a few replicates; a search folder of its own, DIR/screen/) and a front stage (NSGA-II
// on speed against cost, DIR/front/) give each point's mean forward speed, cost of transport (eq. 27) and
// fall rate. The speed axis is cut into bands; in each band the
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
/// and that measured a speed, cheapest screen CoT first (ties by candidate id): at most settings.contenders
/// of the screen's and its moved points, and as many again of the front stage's (is_front_point). Bands
/// ascending.
[[nodiscard]] std::vector<engine::AtlasCell> screen_cells(const std::string& gait,
                                                          const std::vector<engine::AtlasPoint>& points,
                                                          const engine::AtlasSettings& settings);
/// The speed transfer (AtlasSettings::transfer): per donor (each band's cheapest point of the gait, of the
/// screen or of the front stage, as screen_cells ranks them) and target band
/// within `transfer` bands of the donor's, the donor with omega_swing and omega_stance scaled by the target's
/// centre over the donor's mean speed, clamped to their ranges. Its candidate id is kTransferIds + (target
/// band) x 2^20 + the donor's id. Empty when the space lacks either frequency as a continuous dimension, or
/// transfer is 0.
inline constexpr std::uint64_t kTransferIds = 1ull << 50;
/// The front stage's points (AtlasSettings::front_popsize) join the screen's, before the transfer, under
/// their front search's point id plus this.
inline constexpr std::uint64_t kFrontIds = 1ull << 51;
[[nodiscard]] inline bool is_front_point(std::uint64_t candidate) {
  return (candidate & kFrontIds) != 0 && (candidate & kTransferIds) == 0;
}
/// The front stage's search: the screen's space and base with NSGA-II on (v_forward max, cot min), the
/// fall-rate constraint, no validation of its own (the atlas's cells validate).
[[nodiscard]] SearchSpec front_stage_spec(const AtlasSpec& spec);
[[nodiscard]] std::vector<engine::AtlasPoint> transferred_points(
    const SearchSpec& space, const std::vector<engine::AtlasPoint>& screened,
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
/// whether it ranks the same gait's point cheapest among the band's points whose check kept the fall-rate
/// constraint (wherever the other engine's speed took them).
[[nodiscard]] std::vector<engine::AtlasBand> compare_bands(const std::vector<engine::AtlasCell>& cells,
                                                           const engine::AtlasSettings& settings);
/// Where the cheapest gait changes between neighbouring bands (bands with no cell between them break the
/// ladder: no switch is claimed across a gap).
[[nodiscard]] std::vector<engine::AtlasSwitch> gait_switches(const std::vector<engine::AtlasBand>& bands,
                                                             const std::vector<engine::AtlasCell>& cells,
                                                             const engine::AtlasSettings& settings);

/// A cells.jsonl line: which stage ran (transfer, fresh, holdout, preset, check), for which gait and point,
/// and every run's sample. Checked against the spec field by field on resume.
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

/// A gait schedule from an atlas (engine/schedule_json.hpp's speed form): a speed command ramping from the
/// atlas's slowest band's lower edge to its fastest's upper edge over `duration` (blends of at most 0.5 s and
/// 40 % of a band's time), and per band the point its cell chose; of
/// the band's cheapest gait, or with `gait` of that gait's own cells (the same ramp, the gait alone).
/// Only the points' gait parameters are set (a dimension of a scenario field is not a schedule's). Throws
/// ConfigError naming the gait when it has no cell that holds, or the atlas when no band holds.
[[nodiscard]] nlohmann::json atlas_schedule(const engine::Atlas& atlas, const std::string& gait,
                                            double duration);
/// `--schedule atlas:DIR` (the cheapest gait per band) or `atlas:DIR:GAIT` (one gait's cells): DIR/atlas.json
/// read and turned into atlas_schedule's JSON.
[[nodiscard]] nlohmann::json atlas_schedule_argument(const std::string& argument, double duration);

struct AtlasOutcome {
  engine::Atlas atlas;
  bool interrupted = false;
  long runs_simulated = 0;  ///< this invocation, screen included
  long lines_resumed = 0;   ///< of cells.jsonl
  std::uint64_t screen_resumed = 0;
  std::vector<std::string> rejected;       ///< lines of either log not counted, "FILE:LINE: why"
  std::vector<std::string> skipped_ramps;  ///< "SCHEDULE: why" for ramp schedules that cannot run
};

/// Runs (or resumes) the atlas in `dir` (created; locked while it runs), on `threads` threads (0: every
/// core). Stops between batches when *stop is set (interrupted; resumable). Throws ConfigError for a folder
/// of other settings, naming what differs.
[[nodiscard]] AtlasOutcome run_atlas(const AtlasSpec& spec, const sim::A1Model& model, int threads,
                                     const std::filesystem::path& dir,
                                     const std::atomic<bool>* stop = nullptr);

}  // namespace gaitsweep::search
