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

// A SAX reader that looks only at floating-point literals: the first one whose digits are not all zero but
// whose value is 0.
struct UnderflowFinder {
  std::optional<std::string> found;
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(nlohmann::json::number_integer_t) { return true; }
  bool number_unsigned(nlohmann::json::number_unsigned_t) { return true; }
  bool number_float(nlohmann::json::number_float_t value, const std::string& literal) {
    if (value != 0.0) return true;
    const std::size_t exponent = literal.find_first_of("eE");
    const std::string mantissa = literal.substr(0, exponent);
    if (mantissa.find_first_of("123456789") == std::string::npos) return true;  // 0, 0.0, 0e5
    found = literal;
    return false;  // stop here
  }
  bool string(std::string&) { return true; }
  bool binary(nlohmann::json::binary_t&) { return true; }
  bool start_object(std::size_t) { return true; }
  bool key(std::string&) { return true; }
  bool end_object() { return true; }
  bool start_array(std::size_t) { return true; }
  bool end_array() { return true; }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) { return false; }
};

}  // namespace

std::optional<std::string> underflowing_number(std::string_view text) {
  UnderflowFinder finder;
  (void)nlohmann::json::sax_parse(text, &finder);
  return finder.found;
}

std::optional<nlohmann::json> try_parse_json(std::string_view text) {
  if (nests_deeper_than(text, kMaxJsonDepth)) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || underflowing_number(text)) return std::nullopt;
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
    nlohmann::json j = nlohmann::json::parse(text);
    if (const std::optional<std::string> tiny = underflowing_number(text)) {
      message.append(": the number ")
          .append(*tiny)
          .append(
              " is too small for a double and would be read as 0; accepted: 0, or a magnitude of at "
              "least 4.9e-324");
      throw ConfigError(message);
    }
    return j;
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
