#pragma once
// RunResult as JSON, with keys in the seed's symbols (v_base, cot, duty_cycle, duty_ratio,
// objective, fallen, dx, dq0, ...). Undefined quantities are null; no NaN is ever written.

#include <nlohmann/json.hpp>

#include "engine/run_result.hpp"

namespace gaitsweep::engine {

[[nodiscard]] nlohmann::json to_json(const RunResult& r);
}  // namespace gaitsweep::engine
