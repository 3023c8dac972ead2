#include "engine/json_input.hpp"

#include <string>

#include "engine/config_error.hpp"

namespace gaitsweep::engine {
namespace {

// The deepest nesting of arrays and objects, counted outside strings (a linear scan, no recursion).
bool nests_deeper_than(std::string_view text, int limit) {
  int depth = 0;
  bool in_string = false;
  bool escaped = false;
  for (const char c : text) {
    if (in_string) {
      if (escaped)
        escaped = false;
      else if (c == '\\')
        escaped = true;
      else if (c == '"')
        in_string = false;
      continue;
    }
    if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return false;
}

}  // namespace

std::optional<nlohmann::json> try_parse_json(std::string_view text) {
  if (nests_deeper_than(text, kMaxJsonDepth)) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  return j;
}

nlohmann::json parse_json_input(std::string_view text, std::string_view where) {
  std::string message(where);
  if (nests_deeper_than(text, kMaxJsonDepth)) {
    const std::string limit = std::to_string(kMaxJsonDepth);
    message.append(": nested deeper than ").append(limit).append(" levels; accepted: at most ").append(limit);
    throw ConfigError(message);
  }
  if (const std::size_t nul = text.find('\0'); nul != std::string_view::npos) {
    std::size_t line = 1;
    for (std::size_t i = 0; i < nul; ++i) line += text[i] == '\n' ? 1 : 0;
    message.append(": a NUL byte at offset ")
        .append(std::to_string(nul))
        .append(" (line ")
        .append(std::to_string(line))
        .append("); accepted: JSON text, which has none");
    throw ConfigError(message);
  }
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    // e.what() is "[json.exception.parse_error.101] parse error at line 1, column 5: ..." or, for a number
    // beyond a double (1e400), "[json.exception.out_of_range.406] number overflow parsing '1e400'"; keep
    // what follows the bracket.
    const std::string_view why = e.what();
    const std::size_t at = why.find("] ");
    message.append(": not valid JSON (")
        .append(why.substr(at == std::string_view::npos ? 0 : at + 2))
        .append(")");
    throw ConfigError(message);
  }
}

std::string json_difference(const nlohmann::json& a, const nlohmann::json& b) {
  if (!a.is_object() || !b.is_object()) return a == b ? "" : a.dump() + " (" + b.dump() + ")";
  nlohmann::json keys = nlohmann::json::object();
  for (const auto& [k, v] : a.items()) keys[k] = true;
  for (const auto& [k, v] : b.items()) keys[k] = true;
  std::string out;
  for (const auto& [k, unused] : keys.items()) {
    const nlohmann::json x = a.value(k, nlohmann::json()), y = b.value(k, nlohmann::json());
    if (x != y) out += (out.empty() ? "" : ", ") + k + " " + x.dump() + " (" + y.dump() + ")";
  }
  return out;
}

}  // namespace gaitsweep::engine
