#include "reports/junit.hpp"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include "engine/file_io.hpp"
#include "reports/html_page.hpp"

namespace gaitsweep::reports {

std::string junit_xml(const std::vector<JunitCase>& checks) {
  std::ostringstream out;
  auto failed = [](const JunitCase* c) { return !c->passed; };
  std::vector<const JunitCase*> all;
  for (const JunitCase& c : checks) all.push_back(&c);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"gaitsweep bench\" tests=\""
      << checks.size() << "\" failures=\"" << std::count_if(all.begin(), all.end(), failed) << "\">\n";
  std::vector<std::string> suites;
  for (const JunitCase& c : checks)
    if (std::find(suites.begin(), suites.end(), c.suite) == suites.end()) suites.push_back(c.suite);
  for (const std::string& suite : suites) {
    std::vector<const JunitCase*> in;
    for (const JunitCase* c : all)
      if (c->suite == suite) in.push_back(c);
    out << "  <testsuite name=\"" << markup_escaped(suite) << "\" tests=\"" << in.size() << "\" failures=\""
        << std::count_if(in.begin(), in.end(), failed) << "\">\n";
    for (const JunitCase* c : in) {
      out << "    <testcase classname=\"gaitsweep.bench." << markup_escaped(suite) << "\" name=\""
          << markup_escaped(c->name) << "\"";
      if (c->passed)
        out << "/>\n";
      else
        out << ">\n      <failure message=\"" << markup_escaped(c->message) << "\"/>\n    </testcase>\n";
    }
    out << "  </testsuite>\n";
  }
  out << "</testsuites>\n";
  return out.str();
}

void write_junit(const std::filesystem::path& path, const std::vector<JunitCase>& checks) {
  engine::write_file(path, junit_xml(checks));
}

}  // namespace gaitsweep::reports
