#pragma once
// RunResult as JSON, with keys in the seed's symbols (v_base, cot, duty_cycle, duty_ratio,
// objective, fallen, dx, dq0, ...). Undefined quantities are null; no NaN is ever written.

#include <string_view>

#include <nlohmann/json.hpp>

#include "engine/run_result.hpp"

namespace gaitsweep::engine {

[[nodiscard]] nlohmann::json to_json(const RunResult& r);

/// The inverse of to_json: to_json(run_result_from_json(to_json(r))) == to_json(r). A metric missing from
/// `j` keeps its default (lines written before it existed); a null one is NaN for a plain number. Throws
/// ConfigError naming `where` and the key for a value of the wrong type.
[[nodiscard]] RunResult run_result_from_json(const nlohmann::json& j, std::string_view where);

}  // namespace gaitsweep::engine
