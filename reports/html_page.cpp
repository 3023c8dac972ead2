#include "reports/html_page.hpp"

#include <string>

namespace gaitsweep::reports {
std::string_view embedded_page_css();
std::string_view embedded_report_js();
std::string_view embedded_replay_js();
#ifdef GAITSWEEP_HAVE_THREE_JS
std::string_view embedded_three_js();
#endif

namespace {

// Text inside <script> or <title> must not close it early: JSON strings get "<" as \u003c, HTML text escapes.
std::string script_safe_json(const nlohmann::json& data) {
  const std::string text = data.dump();
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

}  // namespace

std::string markup_escaped(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

bool replay_pages_available() {
#ifdef GAITSWEEP_HAVE_THREE_JS
  return true;
#else
  return false;
#endif
}

std::string html_page(PageKind kind, std::string_view title, const nlohmann::json& data) {
  std::string page;
  page += "<!doctype html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  page += markup_escaped(title);
  page += "</title>\n<style>\n";
  page += embedded_page_css();
  page += "</style>\n</head>\n<body class=\"";
  page += kind == PageKind::report ? "report" : "replay";
  page += "\" data-ready=\"false\" data-errors=\"0\">\n<h1>";
  page += markup_escaped(title);
  page += "</h1>\n<main id=\"app\"></main>\n<pre id=\"errors\" hidden></pre>\n";
  // The page marks its own errors (Chromium logs console messages at one level): see page.css's #errors.
  page +=
      "<script>window.addEventListener('error', function (e) { var b = document.body; "
      "b.dataset.errors = String(Number(b.dataset.errors) + 1); var p = document.getElementById('errors'); "
      "p.hidden = false; p.textContent += 'GAITSWEEP-PAGE-ERROR: ' + e.message + ' (' + e.filename + ':' + "
      "e.lineno + ')\\n'; console.error('GAITSWEEP-PAGE-ERROR: ' + e.message); });</script>\n";
  if (kind == PageKind::replay) {
#ifdef GAITSWEEP_HAVE_THREE_JS
    page +=
        "<script>/* three.js r111, MIT licence, (c) 2010-2019 three.js authors; from Debian libjs-three */\n";
    page += embedded_three_js();
    page += "\n</script>\n";
#endif
  }
  page += "<script>const GAITSWEEP = ";
  page += script_safe_json(data);
  page += ";</script>\n<script>\n";
  page += kind == PageKind::report ? embedded_report_js() : embedded_replay_js();
  page += "\n</script>\n</body>\n</html>\n";
  return page;
}

}  // namespace gaitsweep::reports
