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

// Whether a float literal's digits are not all zero while its value is 0 (1e-400, but not 0.0 or 0e5).
bool underflows(double value, const std::string& literal) {
  if (value != 0.0) return false;
  const std::string_view mantissa = std::string_view(literal).substr(0, literal.find_first_of("eE"));
  return mantissa.find_first_of("123456789") != std::string_view::npos;
}

// nlohmann's own document builder, which also stops at the first float literal too small for a double: one
// pass over the text builds the document and checks it.
class CheckedDomParser : public nlohmann::detail::json_sax_dom_parser<nlohmann::json> {
 public:
  CheckedDomParser(nlohmann::json& out, bool allow_exceptions) : json_sax_dom_parser(out, allow_exceptions) {}
  bool number_float(nlohmann::json::number_float_t value, const std::string& literal) {
    if (!underflows(value, literal)) return json_sax_dom_parser::number_float(value, literal);
    underflow = literal;
    return false;
  }
  std::optional<std::string> underflow;
};

// The SAX reader of underflowing_number: floats only, no document.
struct UnderflowFinder {
  std::optional<std::string> found;
  bool null() { return true; }
  bool boolean(bool) { return true; }
  bool number_integer(nlohmann::json::number_integer_t) { return true; }
  bool number_unsigned(nlohmann::json::number_unsigned_t) { return true; }
  bool number_float(nlohmann::json::number_float_t value, const std::string& literal) {
    if (underflows(value, literal)) found = literal;
    return !found;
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

std::string underflow_message(std::string_view where, std::string_view literal) {
  std::string m(where);
  m.append(": the number ")
      .append(literal)
      .append(
          " is too small for a double and would be read as 0; accepted: 0, or a magnitude of at least "
          "4.9e-324");
  return m;
}

std::optional<nlohmann::json> try_parse_json(std::string_view text) {
  if (nests_deeper_than(text, kMaxJsonDepth)) return std::nullopt;
  nlohmann::json j;
  CheckedDomParser sax(j, false);
  if (!nlohmann::json::sax_parse(text, &sax) || sax.is_errored()) return std::nullopt;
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
    nlohmann::json j;
    CheckedDomParser sax(j, true);  // a syntax error throws as nlohmann::json::parse would
    (void)nlohmann::json::sax_parse(text, &sax);
    if (sax.underflow) throw ConfigError(underflow_message(where, *sax.underflow));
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

std::vector<std::string> for_each_json_line(
    std::string_view text, const std::string& file,
    const std::function<std::optional<std::string>(const nlohmann::json&)>& accept) {
  std::vector<std::string> rejected;
  std::size_t start = 0;
  for (int number = 1; start < text.size(); ++number) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // a torn last line: what it held runs again
    const std::optional<nlohmann::json> line = try_parse_json(text.substr(start, end - start));
    start = end + 1;
    const std::optional<std::string> why =
        line ? accept(*line) : std::optional<std::string>("not valid JSON");
    if (why) rejected.push_back(file + ":" + std::to_string(number) + ": " + *why);
  }
  return rejected;
}

}  // namespace gaitsweep::engine
