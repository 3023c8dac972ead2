// Fuzz target: a run trace (gaitsweep plot TRACE): any bytes end as a named refusal or as a table whose
// columns all have one value per row.

#include <cstdint>

#include "fuzz_input.hpp"
#include "reports/trace_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace gaitsweep;
  const std::filesystem::path csv = fuzz::input_file(fuzz::as_text(data, size), "trace.csv");
  fuzz::expect_clean_refusal([&] {
    const reports::Trace t = reports::read_trace(csv);
    std::size_t rows = 0;
    bool first = true;
    for (const auto& [name, column] : t.columns) {
      if (!first && column.size() != rows) fuzz::fail("columns of different lengths");
      rows = column.size();
      first = false;
    }
  });
  return 0;
}
