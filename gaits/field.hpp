#pragma once
// One field of a value type, declared once (as Drake's Serialize or MuJoCo's X-macro lists): its key, kind,
// unit, accepted range or names, help text, whether the command line has a flag for it, and how to read and
// write it. A table of fields is a FieldTable<Owner, Value>; everything that can be said of any table is
// here: the field of a key, the accepted keys, the accepted values of a field, and the range check whose
// message every table prints. The gait parameters, the scenario, the search specification, the learning
// environment and the learners each declare one table; JSON both ways is the engine's (the scenario's in
// engine/scenario_json.cpp and engine/scenario_fields.cpp, the gait parameters' in engine/params_json.cpp).
//
//   {.key = "g_c", .unit = "m", .min = 0, .max = 0.15, .help = "ground clearance in swing",
//    .get = [](const GaitParams& p) { return p.foot.g_c; },
//    .set = [](GaitParams& p, double v) { p.foot.g_c = v; }}

#include <cmath>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "gaits/config_error.hpp"

namespace gaitsweep::gaits {

enum class FieldKind {
  real,    ///< a real number in [min, max]
  whole,   ///< a whole number in [min, max]
  count,   ///< a non-negative 64-bit integer (seeds)
  flag,    ///< true or false
  choice,  ///< one of `choices`
  text,    ///< a string
  object,  ///< a structured value its setter checks
};

/// Scalars are passed by value, anything else by const reference.
template <class Value>
using FieldArg = std::conditional_t<std::is_scalar_v<Value>, Value, const Value&>;

template <class Owner, class Value>
struct Field {
  std::string_view key = {};  ///< "group.key" for a key inside an object ("objective.w_bv")
  FieldKind kind = FieldKind::real;
  std::string_view unit = {};                            ///< SI; empty or "-" for none
  double min = 0, max = 0;                               ///< real and whole
  std::vector<std::string_view> (*choices)() = nullptr;  ///< choice: the accepted names
  std::string_view help = {};
  bool cli = false;  ///< the command line has --key (underscores as dashes)
  /// Whether the field is written out for this owner; null: always. Fields added after a format was
  /// fixed are left out at their default, so that what earlier versions wrote (and the ids made from it)
  /// stays the same.
  bool (*written)(const Owner&) = nullptr;
  Value (*get)(const Owner&) = nullptr;
  void (*set)(Owner&, FieldArg<Value>) = nullptr;  ///< takes a value the table's checks have accepted
};

template <class Owner, class Value>
using FieldTable = std::vector<Field<Owner, Value>>;

/// The owner and the type of a data member pointer.
template <class M>
struct MemberOf;
template <class O, class M>
struct MemberOf<M O::*> {
  using Owner = O;
  using Type = M;
};

/// Accessors of a numeric member as a double, for tables of numbers: .get = read_member<&Config::gamma>.
template <auto Member>
double read_member(const typename MemberOf<decltype(Member)>::Owner& o) {
  return static_cast<double>(o.*Member);
}
template <auto Member>
void write_member(typename MemberOf<decltype(Member)>::Owner& o, double v) {
  o.*Member = static_cast<typename MemberOf<decltype(Member)>::Type>(v);
}

/// The field of `key`, or nullptr.
template <class Owner, class Value>
[[nodiscard]] const Field<Owner, Value>* find_field(const FieldTable<Owner, Value>& table,
                                                    std::string_view key) {
  for (const Field<Owner, Value>& f : table)
    if (f.key == key) return &f;
  return nullptr;
}

/// Every key, in table order: "omega_swing, omega_stance, mu, ...".
template <class Owner, class Value>
[[nodiscard]] std::string field_keys(const FieldTable<Owner, Value>& table,
                                     std::string_view separator = ", ") {
  std::string keys;
  for (const Field<Owner, Value>& f : table) keys.append(keys.empty() ? "" : separator).append(f.key);
  return keys;
}

/// What a field of this kind and range accepts, for help and errors: "0 <= payload <= 8 [kg]", "0 <= n_steps
/// <= 1e+06, a whole number", "flat | boxes", "true | false", "a string".
[[nodiscard]] std::string accepted_text(FieldKind kind, std::string_view key, double min, double max,
                                        std::string_view unit, const std::vector<std::string_view>& choices);
template <class Owner, class Value>
[[nodiscard]] std::string accepted_values(const Field<Owner, Value>& f) {
  return accepted_text(f.kind, f.key, f.min, f.max, f.unit,
                       f.choices ? f.choices() : std::vector<std::string_view>{});
}

/// Whether a real or whole field holds `v` (finite, within [min, max], whole when it must be).
template <class Owner, class Value>
[[nodiscard]] bool in_range(const Field<Owner, Value>& f, double v) {
  return std::isfinite(v) && v >= f.min && v <= f.max && (f.kind != FieldKind::whole || v == std::floor(v));
}

/// A number as the messages print it (6 significant digits).
[[nodiscard]] std::string out_of_range_value(double v);

/// The message of a value out of range: "[OWNER: ]KEY = VALUE is out of range; expected RANGE".
[[nodiscard]] std::string out_of_range_message(std::string_view owner, FieldKind kind, std::string_view key,
                                               double value, double min, double max, std::string_view unit);

/// Throws ConfigError with out_of_range_message unless in_range(f, v).
template <class Owner, class Value>
void require_in_range(std::string_view owner, const Field<Owner, Value>& f, double v) {
  if (!in_range(f, v)) throw ConfigError(out_of_range_message(owner, f.kind, f.key, v, f.min, f.max, f.unit));
}

/// The real or whole field of `key`; throws ConfigError "[OWNER: ]'KEY' is unknown; accepted: KEYS".
template <class Owner, class Value>
[[nodiscard]] const Field<Owner, Value>& field_of(std::string_view owner,
                                                  const FieldTable<Owner, Value>& table,
                                                  std::string_view key) {
  if (const Field<Owner, Value>* f = find_field(table, key)) return *f;
  throw ConfigError((owner.empty() ? std::string() : std::string(owner) + ": ") + "'" + std::string(key) +
                    "' is unknown; accepted: " + field_keys(table));
}

/// Whether two owners agree on every field of the table (the equality the table defines).
template <class Owner, class Value>
[[nodiscard]] bool equal_fields(const FieldTable<Owner, Value>& table, const Owner& a, const Owner& b) {
  for (const Field<Owner, Value>& f : table)
    if (!(f.get(a) == f.get(b))) return false;
  return true;
}

/// Range-checks every real and whole field of a table of numbers (the first one out of range throws).
template <class Owner>
void validate_fields(std::string_view owner, const FieldTable<Owner, double>& table, const Owner& o) {
  for (const Field<Owner, double>& f : table)
    if (f.kind == FieldKind::real || f.kind == FieldKind::whole) require_in_range(owner, f, f.get(o));
}

/// Sets a field of a table of numbers by key after checking the value (`--set NAME=VALUE`).
template <class Owner>
void set_field(std::string_view owner, const FieldTable<Owner, double>& table, Owner& o, std::string_view key,
               double value) {
  const Field<Owner, double>& f = field_of(owner, table, key);
  if (f.kind == FieldKind::flag && value != 0.0 && value != 1.0)
    throw ConfigError((owner.empty() ? std::string() : std::string(owner) + ": ") + std::string(key) + " = " +
                      out_of_range_value(value) + " is not accepted; expected 0 (false) or 1 (true)");
  if (f.kind == FieldKind::choice)
    throw ConfigError((owner.empty() ? std::string() : std::string(owner) + ": ") + std::string(key) + " = " +
                      out_of_range_value(value) + " is not accepted; accepted: " + accepted_values(f));
  if (f.kind == FieldKind::real || f.kind == FieldKind::whole) require_in_range(owner, f, value);
  f.set(o, value);
}

/// Sets a choice field of a table of numbers by one of its names (held as the name's index); any other
/// field, or a name it does not accept, throws ConfigError naming the field, the text and what is accepted.
template <class Owner>
void set_field_named(std::string_view owner, const FieldTable<Owner, double>& table, Owner& o,
                     std::string_view key, std::string_view name) {
  const Field<Owner, double>& f = field_of(owner, table, key);
  const std::string prefix = (owner.empty() ? std::string() : std::string(owner) + ": ") + std::string(key) +
                             " = '" + std::string(name) + "' is not accepted; accepted: ";
  if (f.kind != FieldKind::choice) throw ConfigError(prefix + accepted_values(f));
  const std::vector<std::string_view> names = f.choices();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) {
      f.set(o, static_cast<double>(i));
      return;
    }
  throw ConfigError(prefix + accepted_values(f));
}

}  // namespace gaitsweep::gaits
