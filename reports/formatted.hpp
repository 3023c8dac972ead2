#pragma once
// printf's formatting into a string: the reports' numbers ("%.3g", "%.1f ± %.1f") written the same way in
// every table, whatever their length.

#include <cstdio>
#include <string>

namespace gaitsweep::reports {

/// `format` (printf's) applied to `args`, as a string of whatever length it takes.
template <class... Args>
std::string formatted(const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  if (n <= 0) return {};
  std::string out(static_cast<std::size_t>(n), '\0');
  std::snprintf(out.data(), out.size() + 1, format, args...);
  return out;
}

/// A number in a table: printf's `format`, "%.4g" (four significant digits) unless stated.
inline std::string number_text(double v, const char* format = "%.4g") {
  return formatted(format, v);
}

}  // namespace gaitsweep::reports
