#pragma once
// Every scenario field, declared once (the field template of gaits/field.hpp): its JSON key, type, unit,
// accepted range, help text and whether `gaitsweep run` has a flag for it. Scenario JSON
// (engine/scenario_json.cpp), validation (engine/scenario.cpp), the list of accepted keys in error messages,
// search dimensions over scenario fields and the CLI flags all read this table.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"
#include "gaits/field.hpp"

namespace gaitsweep::engine {

using FieldKind = gaits::FieldKind;
/// A scenario field (gaits/field.hpp): its value as JSON, numbers as doubles or integers.
using ScenarioField = gaits::Field<Scenario, nlohmann::json>;

/// The table, in a stable order.
[[nodiscard]] const gaits::FieldTable<Scenario, nlohmann::json>& scenario_fields();
/// The field of a key ("payload", "objective.w_bv"), or nullptr.
[[nodiscard]] const ScenarioField* find_scenario_field(std::string_view name);

/// `value` as the field's JSON type (numbers as doubles or integers, "16pi" resolved). Throws ConfigError
/// naming `where`, the field, the value and what is accepted.
[[nodiscard]] nlohmann::json checked_value(const ScenarioField& f, const nlohmann::json& value,
                                           std::string_view where);
/// A command-line word as the JSON value checked_value expects ("-1" is the number -1, "16pi" a string).
[[nodiscard]] nlohmann::json value_from_text(const ScenarioField& f, const std::string& text);
/// Every top-level scenario key, for error messages: "preset, backend, terrain, ..., params".
[[nodiscard]] std::string accepted_scenario_keys();

}  // namespace gaitsweep::engine
