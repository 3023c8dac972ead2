#pragma once
// Samplers in the ask/tell shape: a sampler proposes candidates and is told each finished run's result, in
// index order, so an adaptive sampler stays independent of the thread count. The sweep owns the loop.

#include <cstdint>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "search/candidate.hpp"
#include "search/search_spec.hpp"

namespace gaitsweep::search {

class Sampler {
 public:
  virtual ~Sampler() = default;
  /// The next candidate, or empty when the space is exhausted.
  virtual std::optional<Candidate> ask() = 0;
  /// The result line of a finished run (as written to results.jsonl).
  virtual void tell(const Candidate& c, const nlohmann::json& result) = 0;
  /// How many candidates ask() yields in all.
  [[nodiscard]] virtual std::uint64_t size() const = 0;
};

/// A non-adaptive sampler whose candidates are a fixed sequence: ask() walks at(0), at(1), ... and tell() is
/// ignored. Grid and random sampling are both of this kind, which makes any subset (a shard, a resume) exact.
class IndexedSampler : public Sampler {
 public:
  std::optional<Candidate> ask() final {
    if (next_ >= size()) return std::nullopt;
    return at(next_++);
  }
  void tell(const Candidate&, const nlohmann::json&) final {}
  /// The candidate at a position of the sequence, index < size().
  [[nodiscard]] virtual Candidate at(std::uint64_t index) const = 0;

 private:
  std::uint64_t next_ = 0;
};

/// The sampler the specification names.
[[nodiscard]] std::unique_ptr<Sampler> make_sampler(const SearchSpec& spec);

}  // namespace gaitsweep::search
