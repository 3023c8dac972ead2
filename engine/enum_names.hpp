#pragma once
// Text names of enums, from one table per enum. Each enum declares beside itself, in its own layer,
//
//   constexpr std::array<std::string_view, 3> enum_names(ControllerKind) { return {"joint", "cartesian",
//   "both"}; }
//
// its enumerators' names in declaration order, as JSON and the command line spell them. Every direction
// comes from that table: the name of a value (name_of), the value of a name (parse_enum, find_enum) and the
// accepted list that errors and help print (accepted_names). The table is data, so gaits/ and sim/ declare
// theirs without knowing this header; reading and writing text is the engine's.

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {

/// An enum whose names enum_names(E) gives (found by argument-dependent lookup in the enum's namespace).
template <class E>
concept NamedEnum = std::is_enum_v<E> && requires(E e) {
  { enum_names(e)[0] } -> std::convertible_to<std::string_view>;
};

/// Every name of E, in enumerator order.
template <NamedEnum E>
[[nodiscard]] constexpr auto names_of() {
  return enum_names(E{});
}

/// Every name of E as a list (for CLI11's IsMember and the choices of a field).
template <NamedEnum E>
[[nodiscard]] std::vector<std::string_view> name_list() {
  const auto names = names_of<E>();
  return {names.begin(), names.end()};
}

/// The name of a value ("cartesian").
template <NamedEnum E>
[[nodiscard]] constexpr std::string_view name_of(E value) {
  return enum_names(value)[static_cast<std::size_t>(value)];
}

/// The value named `name`, or nothing.
template <NamedEnum E>
[[nodiscard]] constexpr std::optional<E> find_enum(std::string_view name) {
  const auto names = names_of<E>();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<E>(i);
  return std::nullopt;
}

/// The accepted names for help and errors: "joint, cartesian, both" (or with another separator).
template <NamedEnum E>
[[nodiscard]] std::string accepted_names(std::string_view separator = ", ") {
  std::string list;
  for (std::string_view n : names_of<E>()) list.append(list.empty() ? "" : separator).append(n);
  return list;
}

/// The value named `name`; throws ConfigError `FIELD = 'NAME' is unknown; accepted: a, b, c`.
template <NamedEnum E>
[[nodiscard]] E parse_enum(std::string_view field, std::string_view name) {
  if (const std::optional<E> e = find_enum<E>(name)) return *e;
  throw ConfigError(std::string(field) + " = '" + std::string(name) +
                    "' is unknown; accepted: " + accepted_names<E>());
}

}  // namespace gaitsweep::engine
