#include "reports/training_curves.hpp"

#include <charconv>
#include <sstream>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"

namespace gaitsweep::reports {
namespace {

constexpr std::size_t kCommonColumns = 5;  // iteration .. length_mean

std::string number(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::optional<double> parse_number(const std::string& s, bool may_be_empty, bool& ok) {
  if (s.empty()) {
    ok = may_be_empty;
    return std::nullopt;
  }
  double v = 0;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
  ok = r.ec == std::errc() && r.ptr == s.data() + s.size();
  return v;
}

}  // namespace

std::string curves_header(const std::vector<std::string>& diagnostic_names) {
  std::string h = "iteration,env_steps,episodes,reward_mean,length_mean";
  for (const std::string& n : diagnostic_names) h.append(",").append(n);
  return h.append("\n");
}

std::string curves_line(const CurvesRow& r) {
  std::string s = std::to_string(r.iteration);
  s.append(",").append(std::to_string(r.env_steps)).append(",").append(std::to_string(r.episodes));
  s.append(",").append(r.reward_mean ? number(*r.reward_mean) : "");
  s.append(",").append(r.length_mean ? number(*r.length_mean) : "");
  for (const double v : r.diagnostics) s.append(",").append(number(v));
  return s.append("\n");
}

Curves read_curves(const std::filesystem::path& p) {
  const std::string text = engine::read_file(p, "curves");
  Curves curves;
  std::size_t columns = 0;
  std::size_t start = 0;
  int line_no = 0;
  while (start < text.size()) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // torn last line
    const std::string line = text.substr(start, end - start);
    start = end + 1;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    if (++line_no == 1) {
      if (cells.size() < kCommonColumns ||
          curves_header({}) != line.substr(0, curves_header({}).size() - 1) + "\n")
        throw engine::ConfigError(p.string() + ": line 1 is not a curves header");
      curves.diagnostic_names.assign(cells.begin() + kCommonColumns, cells.end());
      columns = cells.size();
      continue;
    }
    bool ok = cells.size() == columns;
    std::vector<std::optional<double>> v;
    for (std::size_t i = 0; ok && i < cells.size(); ++i)
      v.push_back(parse_number(cells[i], i == 3 || i == 4, ok));
    if (!ok)
      throw engine::ConfigError(p.string() + ": line " + std::to_string(line_no) + " is not a curves row");
    CurvesRow r;
    r.iteration = static_cast<long>(*v[0]);
    r.env_steps = static_cast<long>(*v[1]);
    r.episodes = static_cast<long>(*v[2]);
    r.reward_mean = v[3];
    r.length_mean = v[4];
    for (std::size_t i = kCommonColumns; i < v.size(); ++i) r.diagnostics.push_back(*v[i]);
    curves.rows.push_back(r);
  }
  return curves;
}

std::optional<double> reward_share_at(const std::vector<CurvesRow>& rows, double fraction) {
  if (rows.size() < 2 || !rows.back().reward_mean || *rows.back().reward_mean <= 0.0) return std::nullopt;
  const double at = fraction * static_cast<double>(rows.back().env_steps);
  for (const CurvesRow& r : rows)
    if (static_cast<double>(r.env_steps) >= at) {
      if (!r.reward_mean || &r == &rows.back()) return std::nullopt;
      return *r.reward_mean / *rows.back().reward_mean;
    }
  return std::nullopt;
}

Figure training_figure(const std::vector<CurvesRow>& rows, const std::string& title) {
  Figure f;
  f.title = title;
  f.rows = 2;
  f.cols = 1;
  Series reward{"mean episode reward", {}, {}, Color::blue, false, true};
  Series length{"mean episode length", {}, {}, Color::orange, false, true};
  for (const CurvesRow& r : rows) {
    if (r.reward_mean) {
      reward.x.push_back(static_cast<double>(r.env_steps));
      reward.y.push_back(*r.reward_mean);
    }
    if (r.length_mean) {
      length.x.push_back(static_cast<double>(r.env_steps));
      length.y.push_back(*r.length_mean);
    }
  }
  f.panels.push_back(
      Panel{"reward (last 100 episodes)", "environment steps", "reward", {reward}, {}, {}, {}, {}});
  f.panels.push_back(Panel{
      "episode length (last 100 episodes)", "environment steps", "policy steps", {length}, {}, {}, {}, {}});
  return f;
}

}  // namespace gaitsweep::reports
