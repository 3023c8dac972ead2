// Ranges grown past the bounds an answer lies on (search/expansion.hpp).

#include <gtest/gtest.h>

#include "search/expansion.hpp"

namespace gaitsweep::search {
namespace {

SearchSpec spec() {
  return parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 1.0}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "values": [0.02, 0.03, 0.04]}, {"name": "h", "min": 0.23, "max": 0.28},
                   {"name": "g_c", "min": 0.04, "max": 0.06}],
    "sampler": "random", "trials": 4, "expand": true})"),
                           "test");
}

TEST(Expansion, ABindingBoundMovesOutByTheRangeAndNoFurtherThanTheParameterAllows) {
  const Expansion e = expanded_spec(spec(), {{"d_step", true}, {"h", false}});
  ASSERT_TRUE(e.spec);
  const nlohmann::json& d = (*e.spec)["dimensions"];
  // Values: two more at the end's spacing. A range: its width past the bound (0.23 - 0.05).
  ASSERT_EQ(d[0]["values"].size(), 5u);
  EXPECT_NEAR(d[0]["values"][4].get<double>(), 0.06, 1e-12);
  EXPECT_NEAR(d[1]["min"].get<double>(), 0.18, 1e-12);
  EXPECT_EQ(d[1]["max"], 0.28);
  EXPECT_EQ(d[2]["min"], 0.04);              // not binding: unchanged
  EXPECT_FALSE(e.spec->contains("expand"));  // the grown search does not grow again
  ASSERT_EQ(e.moves.size(), 2u);
  EXPECT_NE(e.moves[0].find("d_step: upper bound 0.04 -> 0.06"), std::string::npos) << e.moves[0];
  // The grown specification is a valid one of its own.
  EXPECT_NO_THROW((void)parse_search_spec(*e.spec, "grown"));
}

TEST(Expansion, ABoundAtTheParametersLimitIsSaidNotMoved) {
  SearchSpec s = parse_search_spec(nlohmann::json::parse(R"({"base": {"duration": 1.0}, "gaits": ["trot"],
    "dimensions": [{"name": "d_step", "min": 0.0, "max": 0.02}], "sampler": "random", "trials": 2})"),
                                   "test");
  const Expansion e = expanded_spec(s, {{"d_step", false}});
  EXPECT_FALSE(e.spec);
  ASSERT_EQ(e.moves.size(), 1u);
  EXPECT_NE(e.moves[0].find("accepted limit"), std::string::npos) << e.moves[0];
}

}  // namespace
}  // namespace gaitsweep::search
