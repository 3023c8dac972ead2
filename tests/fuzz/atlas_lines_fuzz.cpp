// Fuzz target: an atlas folder's cells.jsonl as a resumed `gaitsweep atlas` reads it: every line checked
// against the atlas's settings, a bad one named with its line and dropped (its runs run again), never an
// exception; then what the accepted lines feed (a point's estimate, a cell's choice and claim, the bands and
// the report's tables), which must stay finite and inside what the checks accepted.

#include <cmath>
#include <cstdint>

#include "fuzz_input.hpp"
#include "reports/atlas_report.hpp"
#include "search/atlas.hpp"

namespace {
using namespace gaitsweep;

search::AtlasSpec fuzz_spec() {
  search::AtlasSpec spec;
  spec.screen = search::parse_search_spec(nlohmann::json::parse(R"({
    "base": {"duration": 1.0}, "gaits": ["trot/hand", "walk/hand"],
    "dimensions": [{"name": "omega_swing", "min": 25, "max": 120}, {"name": "omega_stance", "min": 12, "max": 50}],
    "sampler": "lhs", "trials": 6, "replicates": 2, "starts": "per_point", "validate": false})"),
                                          "fuzz");
  spec.settings.fresh = 2;
  spec.settings.holdout = 3;
  return spec;
}

bool finite(const engine::AtlasEstimate& e) {
  return std::isfinite(e.v_mean) && std::isfinite(e.v_std_error) && std::isfinite(e.cot_mean) &&
         std::isfinite(e.cot_std_error) && e.v_std_error >= 0 && e.cot_std_error >= 0 && e.falls <= e.runs &&
         e.measured <= e.runs - e.falls;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const search::AtlasSpec spec = fuzz_spec();
  search::ResumedAtlasLines resumed;
  fuzz::expect_no_exception(
      [&] { resumed = search::resumed_atlas_lines(fuzz::as_text(data, size), spec, "fuzz"); });
  // Every accepted line as a contender of one cell of its gait: estimates, choice, claim, bands, tables.
  std::vector<engine::AtlasCell> cells;
  for (const auto& [key, line] : resumed.done) {
    if (line.samples.empty()) fuzz::fail("an accepted line without samples: " + key);
    const engine::AtlasEstimate e = engine::estimate_of(line.samples);
    if (!finite(e)) fuzz::fail("an estimate that is not finite or does not add up: " + key);
    engine::AtlasCell c;
    c.gait = line.gait;
    c.band = 3;
    c.v_lo = 0.3;
    c.v_hi = 0.4;
    engine::AtlasPoint p;
    p.candidate = line.candidate;
    p.screen = e;
    p.fresh = e;
    c.contenders.push_back(p);
    search::choose(c, spec.settings);
    if (c.chosen) search::judge_claim(c, e, spec.settings);
    cells.push_back(std::move(c));
  }
  fuzz::expect_no_exception([&] {
    engine::Atlas atlas;
    atlas.settings = spec.settings;
    atlas.cells = cells;
    atlas.bands = search::compare_bands(cells, spec.settings);
    for (const engine::AtlasBand& b : atlas.bands)
      if (b.difference && (!std::isfinite(*b.difference) || *b.difference < 0))
        fuzz::fail("a band whose cheapest is not first");
    atlas.switches = search::gait_switches(atlas.bands, cells, spec.settings);
    (void)reports::atlas_bands_table(atlas);
    (void)reports::atlas_csv(atlas);
    const nlohmann::json j = engine::to_json(atlas);
    if (engine::to_json(engine::atlas_from_json(j, "fuzz")) != j) fuzz::fail("atlas.json does not read back");
  });
  return 0;
}
