// Fuzz target: a search specification as the CLI reads it (--spec FILE): JSON text, the nesting limit, the
// spec parser with every validation; then, for a spec it accepts, what the search does next (record it,
// count it, ask for its first candidates and build their scenarios), which must never fail.

#include <cstdint>

#include "engine/json_input.hpp"
#include "engine/scenario.hpp"
#include "fuzz_input.hpp"
#include "search/candidate.hpp"
#include "search/sampler.hpp"
#include "search/search_spec.hpp"

namespace {
using namespace gaitsweep;

void use_accepted(const search::SearchSpec& spec) {
  const search::SearchSpec again = search::parse_search_spec(search::to_json(spec), "record");
  if (search::to_json(again) != search::to_json(spec)) fuzz::fail("the spec record does not round-trip");
  (void)spec.total_runs();
  const std::unique_ptr<search::Sampler> sampler = search::make_sampler(spec);
  for (int k = 0; k < 4; ++k) {
    const std::optional<search::Candidate> c = sampler->ask();
    if (!c) break;
    const engine::Scenario s = search::scenario_for(spec, search::base_scenario(spec, c->gait_index), *c);
    engine::validate(s);  // the parser promised every corner of the space is valid
    (void)search::run_id(s);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::optional<search::SearchSpec> spec;
  fuzz::expect_clean_refusal([&] {
    const nlohmann::json j = engine::parse_json_input(fuzz::as_text(data, size), "fuzz.json");
    spec = search::parse_search_spec(j, "fuzz.json");
  });
  if (spec) fuzz::expect_no_exception([&] { use_accepted(*spec); });
  return 0;
}
