#pragma once
// Every scenario field, declared once: its JSON key, type, unit, accepted range, help text and whether
// `gaitsweep run` has a flag for it. Scenario JSON (engine/scenario_json.cpp), validation
// (engine/scenario.cpp), the list of accepted keys in error messages, search dimensions over scenario fields
// and the CLI flags all read this table.

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/scenario.hpp"

namespace gaitsweep::engine {

enum class FieldKind {
  text,     ///< a string
  choice,   ///< one of `choices`
  number,   ///< a real number in [min, max]; "16pi"-style strings accepted
  integer,  ///< a whole number in [min, max]
  count,    ///< a non-negative 64-bit integer (seeds)
  flag,     ///< true or false
};

struct ScenarioField {
  std::string_view name;  ///< JSON key; "group.key" for a key inside an object ("objective.w_bv")
  FieldKind kind;
  std::string_view unit;
  double min = 0, max = 0;                ///< number and integer
  std::vector<std::string_view> choices;  ///< choice
  std::string_view help;
  bool cli = false;  ///< `gaitsweep run --name` (underscores as dashes)
  /// Left out of the scenario JSON, and so of the run id, at its default: fields added after 0.1.0, so that
  /// the runs of earlier versions keep their ids.
  bool omitted_when_default = false;
  nlohmann::json (*get)(const Scenario&);
  void (*set)(Scenario&, const nlohmann::json&);  ///< takes a value checked_value has accepted
};

/// The table, in a stable order.
[[nodiscard]] const std::vector<ScenarioField>& scenario_fields();
/// The field of a key ("payload", "objective.w_bv"), or nullptr.
[[nodiscard]] const ScenarioField* find_scenario_field(std::string_view name);

/// `value` as the field's JSON type (numbers as doubles or integers, "16pi" resolved). Throws ConfigError
/// naming `where`, the field, the value and what is accepted.
[[nodiscard]] nlohmann::json checked_value(const ScenarioField& f, const nlohmann::json& value,
                                           std::string_view where);
/// A command-line word as the JSON value checked_value expects ("-1" is the number -1, "16pi" a string).
[[nodiscard]] nlohmann::json value_from_text(const ScenarioField& f, const std::string& text);
/// What a field accepts, for help and errors: "0 <= payload <= 8 [kg]", "flat | boxes", "true | false".
[[nodiscard]] std::string accepted_values(const ScenarioField& f);
/// Every top-level scenario key, for error messages: "preset, backend, terrain, ..., params".
[[nodiscard]] std::string accepted_scenario_keys();

}  // namespace gaitsweep::engine
