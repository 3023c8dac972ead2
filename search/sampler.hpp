#pragma once
// Samplers in the ask/tell shape. The sweep asks for candidates, runs them, and tells the sampler each
// finished run's record, in candidate-index order, batch after batch; on a resume it asks the same sampler
// again from scratch and tells it the logged records in the same order, so an adaptive sampler reaches
// exactly the state it had. The contract every sampler keeps (tests/search/sampler_contract_test.cpp):
//  - indices of asked candidates increase;
//  - ask() returns empty when it has nothing to propose until it is told the candidates it has given out
//    (exhausted() false), or when the space is done (exhausted() true);
//  - what it proposes depends on the records it was told, never on how asks and tells were batched.
// Then a search gives the same candidates and results for any thread count, batch size or interruption.

#include <cstdint>
#include <memory>
#include <optional>

#include "engine/records/run_record.hpp"
#include "search/candidate.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

class Sampler {
 public:
  virtual ~Sampler() = default;
  /// The next candidate, or empty (see exhausted()).
  virtual std::optional<Candidate> ask() = 0;
  /// A finished run of a candidate this sampler gave out.
  virtual void tell(const Candidate& c, const engine::RunRecord& record) = 0;
  /// True once ask() will never propose again.
  [[nodiscard]] virtual bool exhausted() const = 0;
  /// Whether tell() changes what ask() proposes. An adaptive sampler sees every record, so its search cannot
  /// be split into shards.
  [[nodiscard]] virtual bool adaptive() const = 0;
  /// How many candidates it proposes in all, when known in advance.
  [[nodiscard]] virtual std::optional<std::uint64_t> size() const { return std::nullopt; }
};

/// A non-adaptive sampler whose candidates are a fixed sequence: ask() walks at(0), at(1), ... and tell() is
/// ignored. Grid and random sampling are both of this kind, which makes any subset (a shard, a resume) exact.
class IndexedSampler : public Sampler {
 public:
  std::optional<Candidate> ask() final {
    if (next_ >= count()) return std::nullopt;
    return at(next_++);
  }
  void tell(const Candidate&, const engine::RunRecord&) final {}
  [[nodiscard]] bool exhausted() const final { return next_ >= count(); }
  [[nodiscard]] bool adaptive() const final { return false; }
  [[nodiscard]] std::optional<std::uint64_t> size() const final { return count(); }
  /// How many candidates the sequence has.
  [[nodiscard]] virtual std::uint64_t count() const = 0;
  /// The candidate at a position of the sequence, index < count().
  [[nodiscard]] virtual Candidate at(std::uint64_t index) const = 0;
  /// The distinct points of the space (count() / replicates), and point p as a candidate (replicate 0).
  /// Racing and halving draw their point sets from here.
  [[nodiscard]] virtual std::uint64_t points() const = 0;
  [[nodiscard]] virtual Candidate point(std::uint64_t p) const = 0;

 private:
  std::uint64_t next_ = 0;
};

/// The sampler the specification names: grid, random or cmaes, with racing or halving when it asks for them,
/// ending with the validation stage (search/validation_sampler.hpp) unless "validate" is false.
[[nodiscard]] std::unique_ptr<Sampler> make_sampler(const SearchSpec& spec);
/// The same without the validation stage: what one shard of a sharded search runs (the screen, then the
/// refinement stage when the spec asks for one).
[[nodiscard]] std::unique_ptr<Sampler> make_search_stage(const SearchSpec& spec);
/// The screen alone: the fixed points (with racing or halving) or CMA-ES.
[[nodiscard]] std::unique_ptr<Sampler> make_screen(const SearchSpec& spec);
/// The fixed sequence a specification's points come from (grid, random or lhs; racing and halving draw their
/// points from it); empty for CMA-ES, whose points depend on results.
[[nodiscard]] std::unique_ptr<IndexedSampler> make_point_set(const SearchSpec& spec);

}  // namespace gaitsweep::search
