// The HTML report and the 3D replay in a real browser: headless Chromium (Debian's chromium) loads each page
// from file://, with WebGL through SwiftShader. The pages mark their state on <body> (data-ready,
// data-errors, rows, series, frames, ...) and every uncaught error both there and on the console; the tests
// read the DOM Chromium dumps after the page's timers ran, its console log, and a screenshot.

#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {
namespace fs = std::filesystem;
using gaitsweep::testing::slurp;

const char* kChromium = "/usr/bin/chromium";

fs::path work() {
  return gaitsweep::testing::scratch_dir("browser");
}

int shell(const std::string& cmd) {
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

struct Page {
  std::string dom, console;
};

// Chromium with a throw-away profile (nothing left behind), no network, SwiftShader for WebGL.
std::string chromium(const std::string& args) {
  const fs::path profile = work() / "profile";
  return "XDG_CONFIG_HOME=" + profile.string() + " XDG_CACHE_HOME=" + profile.string() + " timeout 120 " +
         kChromium +
         " --headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --no-first-run "
         "--disable-background-networking --disable-component-update --disable-sync --disable-quic "
         "--user-data-dir=" +
         profile.string() + " --virtual-time-budget=20000 " + args;
}

Page load(const fs::path& page, const std::string& hash = "") {
  const fs::path dom = work() / "dom.html", log = work() / "console.txt";
  const int rc = shell(chromium("--enable-logging=stderr --dump-dom 'file://" + page.string() + hash + "' >" +
                                dom.string() + " 2>" + log.string()));
  EXPECT_EQ(rc, 0) << slurp(log);
  return {slurp(dom), slurp(log)};
}

// The value of data-NAME on <body>, or "" when absent.
std::string body_data(const Page& p, const std::string& name) {
  std::smatch body;
  if (!std::regex_search(p.dom, body, std::regex("<body[^>]*>"))) return "";
  const std::string tag = body.str();
  std::smatch m;
  if (!std::regex_search(tag, m, std::regex("data-" + name + "=\"([^\"]*)\""))) return "";
  return m[1].str();
}

void expect_clean(const Page& p) {
  EXPECT_EQ(body_data(p, "ready"), "true") << p.console;
  EXPECT_EQ(body_data(p, "errors"), "0") << p.dom.substr(0, 2000);
  EXPECT_EQ(p.console.find("GAITSWEEP-PAGE-ERROR"), std::string::npos) << p.console;
  EXPECT_EQ(p.console.find("Uncaught"), std::string::npos) << p.console;
}

class Pages : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << "no " << kChromium << " (apt-get install chromium)";
  }
};

TEST_F(Pages, TheReportOfASearchHoldsEveryRunAndItsSeries) {
  const fs::path dir = work() / "search";
  fs::remove_all(dir);
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " search --preset smoke --no-validate --quiet --out " +
                  dir.string()),
            0);
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " report --html " + dir.string() + " >/dev/null"), 0);
  const std::string log = slurp(dir / "results.jsonl");
  const long runs = std::count(log.begin(), log.end(), '\n');
  ASSERT_EQ(runs, 24);
  Page p = load(dir / "report.html");
  expect_clean(p);
  EXPECT_EQ(body_data(p, "rows"), std::to_string(runs));
  EXPECT_EQ(body_data(p, "series"), "2");  // the best score over the search, for trot and walk
  EXPECT_EQ(body_data(p, "scatter-plots"), "3");
  EXPECT_EQ(body_data(p, "scatter-points"), std::to_string(3 * runs));
  EXPECT_EQ(body_data(p, "parallel-lines"), "24");
  // The table rows in the DOM, and the filter: walk runs with g_c = 0.05 are 4 of the 24.
  const std::size_t table = p.dom.find("<table id=\"rows\">");
  ASSERT_NE(table, std::string::npos);
  const std::string rows = p.dom.substr(table, p.dom.find("</table>", table) - table);
  const std::regex row("<tr><td class=\"text\">(trot|walk)</td>");
  EXPECT_EQ(std::distance(std::sregex_iterator(rows.begin(), rows.end(), row), std::sregex_iterator()), runs);
  p = load(dir / "report.html", "#gait=walk&filter=g_c=0.05");
  expect_clean(p);
  EXPECT_EQ(body_data(p, "rows"), "4");
  // Issue 26, class 5: a hash that is no valid escape still renders; "%" matches no run.
  p = load(dir / "report.html", "#filter=%");
  expect_clean(p);
  EXPECT_EQ(body_data(p, "rows"), "0");
}

TEST_F(Pages, TheReportOfARacedSearchListsCandidates) {
  const fs::path dir = work() / "race";
  fs::remove_all(dir);
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " search --preset smoke-race --quiet --out " + dir.string()),
            0);
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " report --html " + dir.string() + " >/dev/null"), 0);
  const std::string csv = slurp(dir / "candidates.csv");
  const long candidates = std::count(csv.begin(), csv.end(), '\n') - 1;
  ASSERT_GT(candidates, 0);
  const Page p = load(dir / "report.html");
  expect_clean(p);
  EXPECT_EQ(body_data(p, "rows"), std::to_string(candidates));
  EXPECT_NE(p.dom.find(" ± "), std::string::npos);  // mean +- s.e.
}

TEST_F(Pages, TheReplayPlaysToTheEndAndAgreesWithTheSimulation) {
  const fs::path page = work() / "run.html", json = work() / "run.json";
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " run --gait trot --duration 2 --terrain boxes --replay " +
                  page.string() + " --json " + json.string() + " >/dev/null"),
            0);
  const Page p = load(page, "#autoplay=8");
  expect_clean(p);
  EXPECT_EQ(body_data(p, "frames"), "101");  // 2 s at 50 frames per second, and t = 0
  EXPECT_EQ(body_data(p, "last-frame-reached"), "true");
  EXPECT_EQ(body_data(p, "series"), "6");  // four CPG legs, roll, pitch
  // The page's own kinematics put every foot where the simulation had it.
  EXPECT_LT(std::stod(body_data(p, "max-foot-error")), 1e-9);
  EXPECT_GT(std::stoi(body_data(p, "lit-pixels")), 5000);

  // A screenshot is not an empty canvas: compare with one of a page holding only a blank canvas.
  const fs::path blank = work() / "blank.html", shot = work() / "replay.png", empty = work() / "blank.png";
  std::ofstream(blank) << "<!doctype html><body><canvas width=960 height=420></canvas></body>";
  ASSERT_EQ(shell(chromium("--window-size=1000,800 --screenshot=" + shot.string() + " 'file://" +
                           page.string() + "' 2>/dev/null")),
            0);
  ASSERT_EQ(shell(chromium("--window-size=1000,800 --screenshot=" + empty.string() + " 'file://" +
                           blank.string() + "' 2>/dev/null")),
            0);
  ASSERT_TRUE(fs::exists(shot) && fs::exists(empty));
  EXPECT_NE(slurp(shot), slurp(empty));
  EXPECT_GT(fs::file_size(shot), 4 * fs::file_size(empty));  // a drawn scene compresses far worse
}

TEST_F(Pages, AReplayOfATraceFileTakesTheTerrainFromTheRunsJson) {
  const fs::path trace = work() / "t.csv", json = work() / "t.json", page = work() / "t.html";
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " run --gait pace --duration 1 --terrain boxes --trace " +
                  trace.string() + " --json " + json.string() + " >/dev/null"),
            0);
  ASSERT_EQ(shell(std::string(GAITSWEEP_BIN) + " replay " + trace.string() + " --json " + json.string() +
                  " --fps 20 --out " + page.string() + " >/dev/null"),
            0);
  const std::string html = slurp(page);
  // Nothing to fetch: every script and style is inline.
  EXPECT_EQ(html.find("<script src"), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_NE(html.find("three.js r111"), std::string::npos);  // the library itself is in the page
  const Page p = load(page);
  expect_clean(p);
  EXPECT_EQ(body_data(p, "frames"), "21");
  EXPECT_NE(html.find("\"half_extents\""), std::string::npos);  // the box field is drawn
  EXPECT_EQ(
      shell(std::string(GAITSWEEP_BIN) + " replay " + (work() / "missing.csv").string() + " 2>/dev/null"), 2);
}

}  // namespace
