#pragma once
// A deterministic share of a search: shard i of N takes the candidates whose index is i modulo N.

#include <cstdint>
#include <string>

namespace gaitsweep::search {

struct Shard {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  [[nodiscard]] bool owns(std::uint64_t candidate_index) const { return candidate_index % count == index; }
  [[nodiscard]] std::string to_string() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// "i/N" with 0 <= i < N, or "auto": a Slurm array's SLURM_ARRAY_TASK_ID (minus SLURM_ARRAY_TASK_MIN, if set)
/// and SLURM_ARRAY_TASK_COUNT. Throws ConfigError naming the value and the accepted forms.
[[nodiscard]] Shard parse_shard(const std::string& text);

}  // namespace gaitsweep::search
