#pragma once
// JSON that comes from outside (specs, parameter files, baselines, search records, log lines): parsed only
// when its nesting is within a limit, so a hostile file cannot exhaust the stack of any code that walks it.

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace gaitsweep::engine {

/// No file gaitsweep reads nests deeper than a few levels; 64 leaves room and is far from any stack limit.
inline constexpr int kMaxJsonDepth = 64;

/// The first number literal of JSON `text` too small for a double (1e-400: non-zero digits that a parser
/// reads as 0), or nothing. A document holding one is refused: a value silently read as 0 is not the one
/// written.
[[nodiscard]] std::optional<std::string> underflowing_number(std::string_view text);
/// "WHERE: the number LITERAL is too small for a double and would be read as 0; accepted: ..."
[[nodiscard]] std::string underflow_message(std::string_view where, std::string_view literal);

/// The parsed document, or nullopt when the text is not JSON, nests deeper than kMaxJsonDepth or holds a
/// number too small for a double (underflowing_number).
[[nodiscard]] std::optional<nlohmann::json> try_parse_json(std::string_view text);

/// The parsed document; otherwise ConfigError "WHERE: not valid JSON (...)", "WHERE: nested deeper ..." or
/// "WHERE: the number 1e-400 is too small ...".
[[nodiscard]] nlohmann::json parse_json_input(std::string_view text, std::string_view where);

/// Reads a JSON-lines text as a resumed folder's log: each complete line parsed and handed to `accept`,
/// which returns why it refuses the line, or nothing; a torn last line (no newline) is dropped unread.
/// Returns "FILE:LINE: why" for every line refused or not JSON ("not valid JSON").
[[nodiscard]] std::vector<std::string> for_each_json_line(
    std::string_view text, const std::string& file,
    const std::function<std::optional<std::string>(const nlohmann::json&)>& accept);

/// The top-level keys whose values differ between two objects, as "key A (B)" joined by ", " (a key missing
/// on one side shows as null); empty when they are equal. For messages that name what changed.
[[nodiscard]] std::string json_difference(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace gaitsweep::engine
