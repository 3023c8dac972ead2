// Shards: their union is the whole space exactly; their parsing.

#include "search/shard.hpp"

#include <set>

#include <gtest/gtest.h>

#include "search/grid_sampler.hpp"
#include "search/random_sampler.hpp"
#include "search/search_spec.hpp"
#include "search/spec_fixtures.hpp"

namespace gaitsweep::search {
namespace {
using fixtures::small;
TEST(Shard, UnionOfShardsIsTheWholeSpaceExactly) {
  const SearchSpec s = parse_search_spec(small(), "x");
  for (std::uint64_t n : {1u, 2u, 3u, 5u, 18u, 40u}) {
    std::multiset<std::uint64_t> all;
    for (std::uint64_t i = 0; i < n; ++i) {
      const Shard sh{i, n};
      GridSampler g(s);
      while (auto c = g.ask())
        if (sh.owns(c->index)) all.insert(c->index);
    }
    ASSERT_EQ(all.size(), 18u) << n;
    for (std::uint64_t k = 0; k < 18; ++k) EXPECT_EQ(all.count(k), 1u);
  }
}

TEST(Shard, Parsing) {
  EXPECT_EQ(parse_shard("2/5").index, 2u);
  EXPECT_THROW((void)parse_shard("5/5"), std::invalid_argument);
  EXPECT_THROW((void)parse_shard("a/b"), std::invalid_argument);
  ::setenv("SLURM_ARRAY_TASK_ID", "3", 1);
  ::setenv("SLURM_ARRAY_TASK_COUNT", "4", 1);
  ::setenv("SLURM_ARRAY_TASK_MIN", "0", 1);
  EXPECT_EQ(parse_shard("auto").to_string(), "3/4");
  // Out of range, or below the array's first index: the message shows what the environment held.
  auto message = [](const char* text) {
    try {
      (void)parse_shard(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  ::setenv("SLURM_ARRAY_TASK_ID", "5", 1);
  EXPECT_EQ(
      message("auto"),
      "--shard auto (SLURM_ARRAY_TASK_ID \"5\", SLURM_ARRAY_TASK_COUNT \"4\", SLURM_ARRAY_TASK_MIN \"0\") is "
      "out of range: shard 5 of 4; expected 0 <= i < N");
  ::setenv("SLURM_ARRAY_TASK_MIN", "6", 1);
  EXPECT_NE(message("auto").find("expected SLURM_ARRAY_TASK_MIN <= SLURM_ARRAY_TASK_ID"), std::string::npos);
  ::unsetenv("SLURM_ARRAY_TASK_MIN");
  EXPECT_EQ(message("5/5"), "--shard 5/5 is out of range: shard 5 of 5; expected 0 <= i < N");
  ::unsetenv("SLURM_ARRAY_TASK_ID");
  EXPECT_NE(message("auto").find("SLURM_ARRAY_TASK_ID unset"), std::string::npos) << message("auto");
  ::unsetenv("SLURM_ARRAY_TASK_COUNT");
}

}  // namespace
}  // namespace gaitsweep::search
