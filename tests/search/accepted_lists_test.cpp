// Every "accepted: ..." list an error prints is its table's own list: provoke each table's unknown-key error,
// read the list back from the message, and compare it with the keys the table declares.

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "engine/scenario_fields.hpp"
#include "engine/scenario_json.hpp"
#include "gaits/gait_params.hpp"
#include "rl/env_config.hpp"
#include "rl/learn/ppo.hpp"
#include "rl/learn/sac.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {
namespace {

// The text after "accepted: " up to the end of the message.
std::string accepted_list(const std::function<void()>& provoke) {
  try {
    provoke();
  } catch (const std::invalid_argument& e) {
    const std::string m = e.what();
    const std::size_t at = m.find("accepted: ");
    return at == std::string::npos ? "(no list in: " + m + ")" : m.substr(at + 10);
  }
  return "(no error)";
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

TEST(AcceptedLists, EveryErrorListsItsTable) {
  // Gait parameters.
  gaits::GaitParams p;
  EXPECT_EQ(accepted_list([&] { gaits::set_param(p, "step_length", 1); }),
            gaits::field_keys(gaits::param_table()));
  // Scenario keys.
  engine::Scenario s;
  // An unknown scenario key may be a gait parameter: the error lists both tables.
  EXPECT_EQ(
      accepted_list([&] {
        engine::apply_scenario_json(s, {{"durration", 1}}, "scenario");
      }),
      gaits::field_keys(gaits::param_table()) + " (scenario keys: " + engine::accepted_scenario_keys() + ")");
  EXPECT_EQ(accepted_list([&] {
              engine::apply_scenario_json(s, {{"objective", {{"w_xx", 1}}}}, "scenario");
            }),
            "w_bv, w_fw, w_fb");
  std::string top;
  for (const engine::ScenarioField& f : engine::scenario_fields()) {
    const std::string key(f.key.substr(0, f.key.find('.')));
    if (top.find(key) == std::string::npos) top += (top.empty() ? "" : ", ") + key;
  }
  EXPECT_EQ(engine::accepted_scenario_keys(), top + ", params");
  // Search specification keys.
  EXPECT_EQ(accepted_list([] {
              (void)parse_search_spec({{"gaits", {"trot"}}, {"dimension", {}}}, "spec");
            }),
            accepted_spec_keys());
  EXPECT_EQ(accepted_spec_keys().rfind("description, base, gaits, dimensions, sampler, trials, seed", 0), 0u);
  // The learning environment and the learners.
  rl::EnvConfig env;
  EXPECT_EQ(accepted_list([&] { rl::set_env_field(env, "w_q", 1.0); }), joined(rl::env_field_names()));
  rl::PpoConfig ppo;
  EXPECT_FALSE(rl::set_ppo_field(ppo, "w_q", 1.0));
  EXPECT_TRUE(rl::set_ppo_field(ppo, "n_epochs", 3.0));
  EXPECT_EQ(ppo.n_epochs, 3);
  // Fields of named values take one of their names, and list them otherwise.
  EXPECT_TRUE(rl::set_ppo_field(ppo, "net", std::string("separate")));
  EXPECT_EQ(ppo.net, rl::NetArch::separate);
  EXPECT_EQ(accepted_list([&] { (void)rl::set_ppo_field(ppo, "net", std::string("wide")); }),
            "shared | separate");
  EXPECT_EQ(accepted_list([&] { (void)rl::set_ppo_field(ppo, "net", 1.0); }), "shared | separate");
  rl::set_env_field(env, "reward_energy", std::string("integral"));
  EXPECT_EQ(env.straight.energy, rl::EnergyReward::integral);
  EXPECT_EQ(joined(rl::ppo_field_names()).rfind("gamma, n_steps, batch_size", 0), 0u);
  rl::SacConfig sac;
  EXPECT_FALSE(rl::set_sac_field(sac, "n_epochs", 3.0));
  EXPECT_TRUE(rl::set_sac_field(sac, "hidden_layers", 3.0));
  EXPECT_EQ(sac.hidden.size(), 3u);
}

}  // namespace
}  // namespace gaitsweep::search
