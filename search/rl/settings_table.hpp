#pragma once
// A learner's settings by name (gaitsweep train --set NAME=VALUE): each a double or an int member of the
// config with its range, plus hidden_units and hidden_layers for the config's list of hidden widths.
// Out-of-range values are a ConfigError naming the learner, the field, the value and the range.

#include <cmath>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "engine/config_error.hpp"

namespace gaitsweep::search::rl {

template <class Config>
struct Setting {
  const char* name;
  double lo, hi;
  double Config::*real = nullptr;
  int Config::*whole = nullptr;
};

template <class Config>
class SettingsTable {
 public:
  /// `owner` prefixes the messages ("ppo"); rows list the members; the hidden widths are Config::hidden.
  SettingsTable(const char* owner, std::vector<Setting<Config>> rows)
      : owner_(owner), rows_(std::move(rows)) {
    rows_.push_back({"hidden_units", 1, 4096});
    rows_.push_back({"hidden_layers", 1, 8});
  }

  [[nodiscard]] std::vector<std::string> names() const {
    std::vector<std::string> n;
    for (const Setting<Config>& r : rows_) n.emplace_back(r.name);
    return n;
  }

  /// false when `name` is none of the config's settings.
  bool set(Config& c, std::string_view name, double value) const {
    for (const Setting<Config>& r : rows_) {
      if (name != r.name) continue;
      require_in(r, value, r.real == nullptr);
      if (r.real)
        c.*r.real = value;
      else if (r.whole)
        c.*r.whole = static_cast<int>(value);
      else if (name == "hidden_units")
        c.hidden.assign(c.hidden.size(), static_cast<int>(value));
      else
        c.hidden.resize(static_cast<std::size_t>(value), c.hidden.front());
      return true;
    }
    return false;
  }

  void validate(const Config& c) const {
    for (const Setting<Config>& r : rows_) {
      if (r.real) require_in(r, c.*r.real, false);
      if (r.whole) require_in(r, c.*r.whole, true);
    }
    require_in(rows_.back(), static_cast<double>(c.hidden.size()), true);
    for (const int h : c.hidden) require_in(rows_[rows_.size() - 2], h, true);
  }

 private:
  static std::string str(double v) {
    std::ostringstream o;
    o << v;
    return o.str();
  }
  void require_in(const Setting<Config>& r, double v, bool whole) const {
    if (!(std::isfinite(v) && v >= r.lo && v <= r.hi) || (whole && v != std::floor(v)))
      throw engine::ConfigError(std::string(owner_) + ": " + r.name + " = " + str(v) +
                                " is out of range; accepted: " + (whole ? "whole numbers " : "") + str(r.lo) +
                                " .. " + str(r.hi));
  }

  const char* owner_;
  std::vector<Setting<Config>> rows_;
};

}  // namespace gaitsweep::search::rl
