// The validation's verdict as summary.json, the CLI and report.md show it (reports/validation_summary.hpp):
// here, how a claim says it weighed the falls its hold-out may not have drawn.

#include "reports/validation_summary.hpp"

#include <gtest/gtest.h>

namespace gaitsweep::reports {
namespace {

GaitValidation claimed(std::optional<engine::ClaimFalls> falls) {
  GaitValidation v;
  v.recommended.label = "candidate 7";
  v.recommended.fresh = {.n = 16, .mean = 210, .std_error = 4, .low = 201.5, .high = 218.5};
  v.verdict = "no incumbent";
  v.holdout = engine::MeanInterval{.n = 24, .mean = 199.6, .std_error = 9.5, .low = 180, .high = 219.2};
  v.claim_from_holdout = true;
  v.claim_falls = falls;
  return v;
}

TEST(ValidationSummary, AClaimSaysHowItWeighedTheFalls) {
  const engine::ClaimFalls f{.ended = 3, .runs = 24, .weight = 4.0 / 26, .fall_mean = 0, .fall_std_error = 0};
  const std::vector<std::optional<GaitValidation>> one = {claimed(f)};
  const nlohmann::json j = to_json(*one[0]);
  EXPECT_EQ(j["claim"]["from"], "holdout");
  EXPECT_EQ(j["claim"]["mean"], 199.6);
  EXPECT_EQ(j["claim"]["falls"]["ended"], 3);
  EXPECT_EQ(j["claim"]["falls"]["runs"], 24);
  EXPECT_DOUBLE_EQ(j["claim"]["falls"]["weight"].get<double>(), 4.0 / 26);
  const std::string said = "3 of 24 ended by a fall, a fall weighed at 15.4 %";
  EXPECT_NE(validation_text({"trot"}, one).find(said), std::string::npos) << validation_text({"trot"}, one);
  EXPECT_NE(validation_markdown({"trot"}, one).find("199.6 ± 9.5 [180.0, 219.2] on 24 (" + said + ")"),
            std::string::npos)
      << validation_markdown({"trot"}, one);
  // A claim that weighed nothing (no contender fell) says nothing of falls, and summary.json holds null.
  const std::vector<std::optional<GaitValidation>> plain = {claimed(std::nullopt)};
  EXPECT_TRUE(to_json(*plain[0])["claim"]["falls"].is_null());
  EXPECT_EQ(validation_text({"trot"}, plain).find("ended by a fall"), std::string::npos);
}

}  // namespace
}  // namespace gaitsweep::reports
