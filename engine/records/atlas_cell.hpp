#pragma once
// The records of a gait atlas (search/atlas.hpp), shared by the search that builds it and the reports that
// print it: per gait and speed band, the least cost of transport (eq. 27) found among the points whose mean
// forward speed lies in the band and that rarely fall, validated on fresh replicates; per band, the cheapest
// gait and whether it is told from the runner-up; the speeds at which the cheapest gait changes.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// What one run of an atlas point measured: whether it fell (the framework's rule, or a blow-up), its mean
/// forward speed [m/s] and its cost of transport (eq. 27; empty when undefined).
struct AtlasSample {
  bool fell = false;
  double v_forward = 0.0;
  std::optional<double> cot;
  bool fell_in_switch = false;  ///< a schedule's segment: the fall came within its blend or the second after
};

/// Runs of one point, summarised. Speed and CoT are over the runs that did not fall and have a CoT.
struct AtlasEstimate {
  int runs = 0;
  int falls = 0;
  int measured = 0;                        ///< runs that did not fall and have a CoT: what the means are over
  double v_mean = 0.0, v_std_error = 0.0;  ///< [m/s]
  double cot_mean = 0.0, cot_std_error = 0.0;  ///< [-]
  [[nodiscard]] double fall_rate() const { return runs ? static_cast<double>(falls) / runs : 0.0; }
};
[[nodiscard]] AtlasEstimate estimate_of(const std::vector<AtlasSample>& samples);

/// What an atlas is asked: speed bands of `band_width` from 0 up, in each the least CoT among points whose
/// mean forward speed lies in the band and whose fall rate is at most `max_fall_rate`.
struct AtlasSettings {
  double band_width = 0.1;      ///< [m/s]
  int contenders = 3;           ///< per cell: the screen's cheapest points re-run on fresh replicates
  int fresh = 16;               ///< fresh replicates per contender (paired: replicate k starts alike)
  int holdout = 24;             ///< replicates the chosen point's claim is measured on, unseen by the choice
  double max_fall_rate = 0.05;  ///< the constraint on every stage's fall rate
  double confidence = 0.95;     ///< of the intervals and of "separated"
  /// The speed transfer: each band's cheapest screened point also donates, to each band within `transfer`
  /// bands of its own, the point with both frequencies scaled by that band's centre over its speed
  /// (frequency is the speed knob), run on the screen's replicates; 0 turns it off.
  int transfer = 2;
  /// The speed ramp: the schedule built from the atlas (each band's cheapest gait's point) and each gait's
  /// own (its points, the same ramp) run on this many replicates, each band commanded for
  /// `ramp_seconds_per_band`; 0 turns it off.
  int ramp_replicates = 8;
  double ramp_seconds_per_band = 1.0;
  /// Another physics backend ("mujoco") that re-scores every cell that holds on the hold-out's replicates;
  /// empty for none.
  std::string check_backend;
  /// The front stage: per gait, NSGA-II on (forward speed max, CoT min) under the fall-rate constraint over
  /// the screen's space, front_popsize points a generation for front_generations generations after the first,
  /// each on front_replicates replicates; its points join the screen's. front_popsize 0 turns it off.
  int front_popsize = 24;
  int front_generations = 10;
  int front_replicates = 2;
};

/// One point of the screen (its id, coordinates and estimates).
struct AtlasPoint {
  std::uint64_t candidate = 0;                        ///< the screen's point id (results.jsonl's candidate)
  std::vector<std::pair<std::string, double>> point;  ///< coordinates by dimension, in the space's order
  AtlasEstimate screen;
  std::optional<AtlasEstimate> fresh;  ///< once re-run on fresh replicates
  std::optional<std::uint64_t> from;   ///< a transferred point's donor (a screened point's candidate id)
};

/// A gait's cell: one speed band [v_lo, v_hi).
struct AtlasCell {
  std::string gait;
  int band = 0;  ///< v_lo = band * band_width
  double v_lo = 0.0, v_hi = 0.0;
  std::vector<AtlasPoint> contenders;  ///< the screen's cheapest eligible points of the band, cheapest first
  std::optional<std::size_t> chosen;   ///< into contenders: the least fresh CoT among those that held
  std::optional<AtlasEstimate> claim;  ///< the chosen point on the hold-out replicates
  enum class Verdict {
    holds,           ///< the claim keeps the fall-rate constraint and its mean speed lies in the band
    none_held,       ///< on fresh replicates every contender fell too often or left the band
    claim_fell,      ///< the hold-out fell more often than the constraint allows
    claim_off_band,  ///< the hold-out's mean speed lies outside the band
  } verdict = Verdict::none_held;
  /// With a check backend: the chosen point re-run there on the hold-out's replicates, and whether the two
  /// engines agree: the check keeps the fall-rate constraint and the band, and the difference of the CoT
  /// means' interval holds 0.
  std::optional<AtlasEstimate> check;
  std::optional<bool> engines_agree;
};
[[nodiscard]] std::string verdict_name(AtlasCell::Verdict v);

/// A speed band across gaits: the gaits whose cell holds, cheapest claim first, and whether the cheapest is
/// told from the runner-up (the difference of their claims' means, unpaired: hold-outs of different
/// points).
struct AtlasBand {
  int band = 0;
  double v_lo = 0.0, v_hi = 0.0;
  std::vector<std::string> gaits;    ///< cheapest first
  std::optional<double> difference;  ///< runner-up's CoT minus the cheapest's
  std::optional<double> difference_std_error;
  bool separated = false;  ///< the difference's interval at the atlas's confidence excludes 0
  /// With a check backend: whether it ranks the same gait's point cheapest among this band's points whose
  /// check kept the fall-rate constraint, wherever its speed took them (false too when the cheapest's own
  /// check did not keep it).
  std::optional<bool> engines_agree;
  std::optional<std::string> check_cheapest;  ///< the check backend's cheapest gait of the band
};

/// Where the cheapest gait changes between two neighbouring bands.
struct AtlasSwitch {
  std::string from_gait, to_gait;
  double v_below = 0.0, v_above = 0.0;  ///< the two bands' centres: the switch lies between them [m/s]
  /// Where the two gaits' claims cross, interpolated linearly between the bands, when both gaits hold in
  /// both [m/s].
  std::optional<double> v_cross;
  bool separated = false;             ///< both bands' cheapest are separated from their runner-up
  std::optional<bool> engines_agree;  ///< with a check backend: both agree on both bands' cheapest
  bool decided = false;               ///< separated, and the engines agree where checked
};

/// A gait's preset as the atlas measured it (the hand-tuned point, for comparison).
struct AtlasPreset {
  std::string gait;
  AtlasEstimate estimate;
};

/// One schedule on the speed ramp, per segment over the replicates: the segments' labels and commanded
/// speeds, and what the runs that reached each segment measured there.
struct AtlasRampSegment {
  std::string label;
  double t_start = 0.0, t_end = 0.0;  ///< [s]
  double v_command = 0.0;             ///< [m/s]
  AtlasEstimate estimate;             ///< speed and CoT of the runs standing through it; its falls
  int switch_falls = 0;               ///< of the falls, those within the switch into it
};
struct AtlasRamp {
  std::string schedule;  ///< "atlas" (the cheapest gait per band) or the gait whose own points it runs
  std::vector<AtlasRampSegment> segments;
  AtlasEstimate whole;  ///< over the whole ramp
};

struct Atlas {
  AtlasSettings settings;
  std::vector<AtlasCell> cells;  ///< gait-major, bands ascending
  std::vector<AtlasPreset> presets;
  std::vector<AtlasBand> bands;  ///< ascending, every band with a cell that holds
  std::vector<AtlasSwitch> switches;
  std::vector<AtlasRamp> ramps;  ///< "atlas" first, then the gaits'
};

[[nodiscard]] nlohmann::json to_json(const AtlasEstimate& e);
[[nodiscard]] nlohmann::json to_json(const AtlasSettings& s);
[[nodiscard]] nlohmann::json to_json(const Atlas& a);

/// atlas.json read back (to_json's inverse). Throws ConfigError naming `where`, the field and its value.
[[nodiscard]] Atlas atlas_from_json(const nlohmann::json& j, std::string_view where);

}  // namespace gaitsweep::engine
