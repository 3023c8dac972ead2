#include "reports/replay_page.hpp"

#include <cmath>

#include "engine/config_error.hpp"
#include "engine/file_io.hpp"
#include "gaits/legs.hpp"
#include "reports/html_page.hpp"
#include "reports/model_json.hpp"

namespace gaitsweep::reports {
namespace {

constexpr const char* kJoints[3] = {"hip", "thigh", "calf"};

// The rows kept: one every 1/fps simulated seconds (the trace's own rows when it is sparser), and the last.
std::vector<std::size_t> kept_rows(const std::vector<double>& t, double fps) {
  std::vector<std::size_t> rows;
  double next = -1;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] >= next - 1e-9) {
      rows.push_back(i);
      next = t[i] + 1 / fps;
    }
  if (!t.empty() && rows.back() != t.size() - 1) rows.push_back(t.size() - 1);
  return rows;
}

}  // namespace

nlohmann::json replay_data(const Trace& trace, const sim::A1Model& model, const sim::Terrain& terrain,
                           const ReplayOptions& options) {
  if (!(options.fps > 0 && options.fps <= 1000))
    throw engine::ConfigError("--fps = " + std::to_string(options.fps) +
                              " is out of range; expected 0 < fps <= 1000");
  const std::vector<double>& t = trace.column("t");
  const std::vector<std::size_t> rows = kept_rows(t, options.fps);
  // Columns by group, each a list of trace columns read per kept row.
  auto columns = [&](std::vector<std::string> names) {
    std::vector<const std::vector<double>*> c;
    for (const std::string& n : names) c.push_back(&trace.column(n));
    return c;
  };
  std::vector<std::string> base = {"base_x", "base_y", "base_z", "roll", "pitch", "yaw"}, q, contact, feet,
                           cpg;
  for (const char* leg : gaits::kLegNames) {
    for (const char* j : kJoints) q.push_back(std::string("q_") + leg + "_" + j);
    contact.push_back(std::string("contact_") + leg);
    for (const char* a : {"x", "y", "z"}) feet.push_back(std::string("foot_") + leg + "_w" + a);
    cpg.push_back(std::string("r_") + leg);
    cpg.push_back(std::string("theta_") + leg);
  }
  const bool has_feet =
      trace.has(feet[0]);  // traces before 0.3 lack them: the page then skips its self-check
  nlohmann::json frames = {{"t", nlohmann::json::array()}};
  auto group = [&](const char* key, const std::vector<std::string>& names) {
    nlohmann::json g = nlohmann::json::array();
    const auto c = columns(names);
    for (const std::size_t r : rows) {
      nlohmann::json row = nlohmann::json::array();
      for (std::size_t k = 0; k < c.size(); ++k) {
        const double v = (*c[k])[r];
        // A pose that is not a number draws nothing: name it instead of writing a blank page.
        if (!std::isfinite(v))
          throw engine::ConfigError(trace.source + ": row " + std::to_string(r + 2) + ", column '" +
                                    names[k] + "' is not finite; a replay needs every pose");
        row.push_back(v);
      }
      g.push_back(std::move(row));
    }
    frames[key] = std::move(g);
  };
  for (const std::size_t r : rows) frames["t"].push_back(t[r]);
  group("base", base);
  group("q", q);
  group("contact", contact);
  if (trace.has(cpg[0])) group("cpg", cpg);  // a policy's trace has no CPG
  if (has_feet) group("feet", feet);
  return {{"title", options.title},           {"meta", options.meta},     {"model", model_json(model)},
          {"terrain", terrain_json(terrain)}, {"legs", gaits::kLegNames}, {"frames", frames}};
}

void write_replay_page(const std::filesystem::path& out, const Trace& trace, const sim::A1Model& model,
                       const sim::Terrain& terrain, const ReplayOptions& options) {
  if (!replay_pages_available())
    throw engine::ConfigError(
        "replay: this gaitsweep was built without three.js (Debian libjs-three); install it and rebuild");
  engine::write_file(out,
                     html_page(PageKind::replay, options.title, replay_data(trace, model, terrain, options)));
}

}  // namespace gaitsweep::reports
