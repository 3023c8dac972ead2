#pragma once
// One self-contained HTML page: our stylesheet, the JavaScript libraries embedded at build time (three.js
// from Debian's libjs-three, MIT), the page's data as JSON and the page's own script, all inline, so the file
// works offline from file:// and fetches nothing.

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace gaitsweep::reports {

enum class PageKind { report, replay };

/// Text made safe inside HTML or XML, in an element or a quoted attribute: & < > " as entities.
[[nodiscard]] std::string markup_escaped(std::string_view s);

/// Whether this build embeds three.js (the replay's 3D view needs it).
[[nodiscard]] bool replay_pages_available();

/// The page: <title>, the data as `const GAITSWEEP = {...}` and the page's script.
[[nodiscard]] std::string html_page(PageKind kind, std::string_view title, const nlohmann::json& data);

}  // namespace gaitsweep::reports
