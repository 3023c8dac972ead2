// The learners' settings by name (gaitsweep train --set NAME=VALUE), one field table per learner
// (gaits/field.hpp): each a member of the config with its range, plus hidden_units and hidden_layers for the
// config's list of hidden widths. Kept out of the Torch units, so that checking a training's settings
// needs no Torch.

#include "engine/enum_names.hpp"
#include "gaits/field.hpp"
#include "rl/learn/ppo.hpp"
#include "rl/learn/sac.hpp"

namespace gaitsweep::rl {
namespace {

using gaits::FieldKind;
using gaits::read_member;
using gaits::write_member;

// Every width of the hidden layers (the same for each), and how many there are.
template <class Config>
void add_hidden_rows(gaits::FieldTable<Config, double>& t) {
  t.push_back(
      {.key = "hidden_units",
       .kind = FieldKind::whole,
       .min = 1,
       .max = 4096,
       .help = "units in each hidden layer",
       .get = [](const Config& c) { return c.hidden.empty() ? 1.0 : static_cast<double>(c.hidden.front()); },
       .set = [](Config& c, double v) { c.hidden.assign(c.hidden.size(), static_cast<int>(v)); }});
  t.push_back({.key = "hidden_layers",
               .kind = FieldKind::whole,
               .min = 1,
               .max = 8,
               .help = "hidden layers",
               .get = [](const Config& c) { return static_cast<double>(c.hidden.size()); },
               .set =
                   [](Config& c, double v) {
                     c.hidden.resize(static_cast<std::size_t>(v), c.hidden.empty() ? 64 : c.hidden.front());
                   }});
}

const gaits::FieldTable<PpoConfig, double>& ppo_fields() {
  static const gaits::FieldTable<PpoConfig, double> table = [] {
    gaits::FieldTable<PpoConfig, double> t = {
        {.key = "gamma",
         .min = 0,
         .max = 1,
         .help = "discount",
         .get = read_member<&PpoConfig::gamma>,
         .set = write_member<&PpoConfig::gamma>},
        {.key = "n_steps",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1 << 30,
         .help = "samples per update across all environments (n_steps / envs each)",
         .get = read_member<&PpoConfig::n_steps>,
         .set = write_member<&PpoConfig::n_steps>},
        {.key = "batch_size",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1 << 24,
         .help = "minibatch size",
         .get = read_member<&PpoConfig::batch_size>,
         .set = write_member<&PpoConfig::batch_size>},
        {.key = "learning_rate",
         .min = 0,
         .max = 1,
         .help = "Adam's step size",
         .get = read_member<&PpoConfig::learning_rate>,
         .set = write_member<&PpoConfig::learning_rate>},
        {.key = "n_epochs",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1000,
         .help = "passes over each rollout",
         .get = read_member<&PpoConfig::n_epochs>,
         .set = write_member<&PpoConfig::n_epochs>},
        {.key = "clip_range",
         .min = 0,
         .max = 1,
         .help = "surrogate clipping",
         .get = read_member<&PpoConfig::clip_range>,
         .set = write_member<&PpoConfig::clip_range>},
        {.key = "clip_range_vf",
         .min = 0,
         .max = 100,
         .help = "value clipping (0: none)",
         .get = read_member<&PpoConfig::clip_range_vf>,
         .set = write_member<&PpoConfig::clip_range_vf>},
        {.key = "gae_lambda",
         .min = 0,
         .max = 1,
         .help = "GAE's lambda",
         .get = read_member<&PpoConfig::gae_lambda>,
         .set = write_member<&PpoConfig::gae_lambda>},
        {.key = "vf_coef",
         .min = 0,
         .max = 100,
         .help = "weight of the value loss",
         .get = read_member<&PpoConfig::vf_coef>,
         .set = write_member<&PpoConfig::vf_coef>},
        {.key = "max_grad_norm",
         .min = 0,
         .max = 1e6,
         .help = "gradient-norm clip",
         .get = read_member<&PpoConfig::max_grad_norm>,
         .set = write_member<&PpoConfig::max_grad_norm>},
        {.key = "ent_coef",
         .min = 0,
         .max = 10,
         .help = "entropy bonus",
         .get = read_member<&PpoConfig::ent_coef>,
         .set = write_member<&PpoConfig::ent_coef>},
        {.key = "target_kl",
         .min = 0,
         .max = 10,
         .help = "stop an update's epochs once a minibatch's approximate KL exceeds 1.5 target_kl (0: never)",
         .get = read_member<&PpoConfig::target_kl>,
         .set = write_member<&PpoConfig::target_kl>},
        {.key = "log_std_init",
         .min = -10,
         .max = 2,
         .help = "initial log standard deviation of the policy",
         .get = read_member<&PpoConfig::log_std_init>,
         .set = write_member<&PpoConfig::log_std_init>},
        {.key = "net",
         .kind = FieldKind::choice,
         .choices = engine::name_list<NetArch>,
         .help = "shared: one tanh trunk with a policy and a value head (the course framework's); separate: "
                 "a policy and a value network",
         .get = [](const PpoConfig& c) { return static_cast<double>(c.net); },
         .set = [](PpoConfig& c, double v) { c.net = static_cast<NetArch>(static_cast<int>(v)); }},
    };
    add_hidden_rows(t);
    return t;
  }();
  return table;
}

const gaits::FieldTable<SacConfig, double>& sac_fields() {
  static const gaits::FieldTable<SacConfig, double> table = [] {
    gaits::FieldTable<SacConfig, double> t = {
        {.key = "learning_rate",
         .min = 0,
         .max = 1,
         .help = "Adam's step size",
         .get = read_member<&SacConfig::learning_rate>,
         .set = write_member<&SacConfig::learning_rate>},
        {.key = "buffer_size",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1e8,
         .help = "replay buffer size",
         .get = read_member<&SacConfig::buffer_size>,
         .set = write_member<&SacConfig::buffer_size>},
        {.key = "learning_starts",
         .kind = FieldKind::whole,
         .min = 0,
         .max = 1e8,
         .help = "steps before the first update",
         .get = read_member<&SacConfig::learning_starts>,
         .set = write_member<&SacConfig::learning_starts>},
        {.key = "batch_size",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1 << 20,
         .help = "minibatch size",
         .get = read_member<&SacConfig::batch_size>,
         .set = write_member<&SacConfig::batch_size>},
        {.key = "tau",
         .min = 0,
         .max = 1,
         .help = "Polyak rate of the target critics",
         .get = read_member<&SacConfig::tau>,
         .set = write_member<&SacConfig::tau>},
        {.key = "gamma",
         .min = 0,
         .max = 1,
         .help = "discount",
         .get = read_member<&SacConfig::gamma>,
         .set = write_member<&SacConfig::gamma>},
        {.key = "train_freq",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1e6,
         .help = "steps between updates",
         .get = read_member<&SacConfig::train_freq>,
         .set = write_member<&SacConfig::train_freq>},
        {.key = "gradient_steps",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1e4,
         .help = "gradient steps per update",
         .get = read_member<&SacConfig::gradient_steps>,
         .set = write_member<&SacConfig::gradient_steps>},
        {.key = "init_ent_coef",
         .min = 1e-8,
         .max = 100,
         .help = "initial entropy coefficient",
         .get = read_member<&SacConfig::init_ent_coef>,
         .set = write_member<&SacConfig::init_ent_coef>},
        {.key = "iteration_steps",
         .kind = FieldKind::whole,
         .min = 1,
         .max = 1e8,
         .help = "steps per reported iteration",
         .get = read_member<&SacConfig::iteration_steps>,
         .set = write_member<&SacConfig::iteration_steps>},
    };
    add_hidden_rows(t);
    return t;
  }();
  return table;
}

// Every hidden width is checked, not only the first that hidden_units reads.
template <class Config>
void validate_learner(std::string_view owner, const gaits::FieldTable<Config, double>& table,
                      const Config& c) {
  gaits::validate_fields(owner, table, c);
  const auto& units = *gaits::find_field(table, "hidden_units");
  for (const int h : c.hidden) gaits::require_in_range(owner, units, h);
}

template <class Config>
std::vector<std::string> keys_of(const gaits::FieldTable<Config, double>& table) {
  std::vector<std::string> keys;
  for (const auto& f : table) keys.emplace_back(f.key);
  return keys;
}

template <class Config>
bool set_learner_field(std::string_view owner, const gaits::FieldTable<Config, double>& table, Config& c,
                       std::string_view name, const Setting& value) {
  if (!gaits::find_field(table, name)) return false;
  if (const auto* text = std::get_if<std::string>(&value))
    gaits::set_field_named(owner, table, c, name, *text);
  else
    gaits::set_field(owner, table, c, name, std::get<double>(value));
  return true;
}

}  // namespace

std::vector<std::string> ppo_field_names() {
  return keys_of(ppo_fields());
}
bool set_ppo_field(PpoConfig& c, std::string_view name, const Setting& value) {
  return set_learner_field("ppo", ppo_fields(), c, name, value);
}
void validate(const PpoConfig& c) {
  validate_learner("ppo", ppo_fields(), c);
}

std::vector<std::string> sac_field_names() {
  return keys_of(sac_fields());
}
bool set_sac_field(SacConfig& c, std::string_view name, const Setting& value) {
  return set_learner_field("sac", sac_fields(), c, name, value);
}
void validate(const SacConfig& c) {
  validate_learner("sac", sac_fields(), c);
}

}  // namespace gaitsweep::rl
