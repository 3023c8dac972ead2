// Fuzz target: an envelope folder's levels.jsonl as a resumed `gaitsweep envelope` reads it: every line
// checked against the envelope's settings, a bad one named with its line and dropped (its level runs
// again), never an exception; then what the accepted levels feed (a cell's curve, its 50 % band and the
// Wilson intervals the report prints), which must stay inside the ranges they were checked against.

#include <cmath>
#include <cstdint>

#include "engine/presets.hpp"
#include "fuzz_input.hpp"
#include "search/envelope.hpp"

namespace {
using namespace gaitsweep;

search::EnvelopeSpec fuzz_spec() {
  search::EnvelopeSpec spec;
  spec.gaits = {"trot", "bound"};
  spec.vary = {engine::Disturbance::payload, engine::Disturbance::friction};
  for (engine::Disturbance d : spec.vary) spec.ranges.push_back(search::default_range(d));
  spec.replicates = 16;
  return spec;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const search::EnvelopeSpec spec = fuzz_spec();
  search::ResumedLevels resumed;
  fuzz::expect_no_exception(
      [&] { resumed = search::resumed_levels(fuzz::as_text(data, size), spec, "fuzz"); });
  engine::EnvelopeCell cell;
  for (const auto& [key, l] : resumed.done) {
    if (l.runs != spec.replicates || l.falls < 0 || l.falls > l.runs || l.failed < 0 || l.failed > l.falls ||
        !std::isfinite(l.v_mean) || !std::isfinite(l.level))
      fuzz::fail("an accepted level holds a value its check refuses: " + key);
    const auto [lo, hi] = engine::wilson_interval(l.falls, l.runs);
    if (!(lo >= 0 && lo <= l.fall_rate() && l.fall_rate() <= hi && hi <= 1))
      fuzz::fail("a Wilson interval outside [0, 1] or not about its rate: " + key);
    cell.levels.push_back(l);
  }
  fuzz::expect_no_exception([&] {
    (void)cell.curve();
    if (const auto band = cell.fifty_percent_band(); band && !(band->first <= band->second))
      fuzz::fail("a 50 % band whose ends are reversed");
  });
  return 0;
}
