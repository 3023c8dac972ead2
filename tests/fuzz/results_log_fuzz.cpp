// Fuzz target: a results log (results.jsonl) as report, summary, merge and resume read it: torn lines,
// foreign or malformed records and duplicates must be skipped and counted, never crash or throw.

#include <cstdint>

#include "engine/records/results_log.hpp"
#include "engine/records/run_record.hpp"
#include "fuzz_input.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitsweep;
  const std::filesystem::path log = fuzz::input_file(fuzz::as_text(data, size), "results.jsonl");
  fuzz::expect_no_exception([&] {
    std::size_t in_file_order = 0;
    const engine::LogScan scan =
        engine::for_each_record(log, [&](const engine::RunRecord&) { ++in_file_order; });
    engine::LogScan sorted_scan;
    std::uint64_t last_index = 0;
    const std::size_t sorted = engine::for_each_record_sorted(
        log,
        [&](const engine::RunRecord& r) {
          if (r.index < last_index) fuzz::fail("records out of index order");
          last_index = r.index;
        },
        &sorted_scan);
    // The sorted pass drops duplicates; both passes agree on what is torn.
    if (sorted > in_file_order) fuzz::fail("the sorted pass visited more records than the log holds");
    if (sorted_scan.torn != scan.torn) fuzz::fail("the two passes disagree on torn lines");
  });
  return 0;
}
