#pragma once
// The small fixed inputs the report tests share: a scratch folder, a search log of four runs of two gaits
// (written out of order, as a resumed search leaves them, with a torn tail) and one of replicated points.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "engine/records/run_record.hpp"
#include "test_support.hpp"

namespace gaitsweep::reports::test_fixtures {
namespace fs = std::filesystem;

inline fs::path dir() {
  return testing::scratch_dir("reports");
}
using testing::slurp;

// Ids: 16 hex digits ending in the run's tag (a0, a1, b2, c3).
inline std::string id(const std::string& tag) {
  return std::string(16 - tag.size(), '0') + tag;
}

inline engine::RunRecord record(const std::string& tag, std::uint64_t index, const std::string& gait,
                                double g_c, engine::RunStatus status, double objective, double v_base,
                                std::optional<double> cot, std::optional<double> duty_ratio) {
  engine::RunRecord r;
  r.run_id = id(tag);
  r.index = index;
  r.gait = gait;
  r.gait_index = gait == "trot" ? 0 : 1;
  r.point = {{"g_c", g_c}};
  r.result.status = status;
  r.result.objective = objective;
  r.result.v_base = v_base;
  r.result.cot = cot;
  r.result.duty_ratio = duty_ratio;
  if (status == engine::RunStatus::failed) r.result.failure = "blew up, badly";
  return r;
}

// Four runs of two gaits, written out of order (as a resumed search leaves them), plus a torn tail.
inline fs::path fixed_log() {
  using engine::RunStatus;
  const fs::path p = dir() / "results.jsonl";
  std::ofstream o(p);
  for (const engine::RunRecord& r :
       {record("b2", 2, "walk", 0.05, RunStatus::fallen, 0.0, 0.1, 5.0, std::nullopt),
        record("a0", 0, "trot", 0.04, RunStatus::finished, 120.5, 0.8, 1.5, 1.5),
        record("a1", 1, "trot", 0.05, RunStatus::finished, 130.25, 0.85, 1.4, 1.4),
        record("c3", 3, "walk", 0.04, RunStatus::failed, 0.0, 0.0, std::nullopt, std::nullopt)})
    o << engine::to_json(r).dump() << "\n";
  o << R"({"run_id":"torn","ind)";
  return p;
}

// Two points of trot: point 0 with 4 replicates (objectives 10, 20, 30, 0-as-a-fall), point 1 with 2 (50,
// 60); point 2 at a shorter rung.
inline fs::path replicated_log() {
  using engine::RunStatus;
  const fs::path p = dir() / "replicated.jsonl";
  std::ofstream o(p);
  std::uint64_t index = 0;
  auto put = [&](std::uint64_t candidate, std::uint64_t replicate, double objective, RunStatus status,
                 std::optional<double> rung = std::nullopt) {
    engine::RunRecord r = record(std::string("r") + std::to_string(index), index, "trot",
                                 0.04 + 0.01 * candidate, status, objective, 0.5, 1.0, 1.0);
    r.candidate = candidate;
    r.replicate = replicate;
    r.rung = rung;
    ++index;
    o << engine::to_json(r).dump() << "\n";
  };
  put(0, 0, 10, RunStatus::finished);
  put(0, 1, 20, RunStatus::finished);
  put(0, 2, 30, RunStatus::finished);
  put(0, 3, 0, RunStatus::fallen);
  put(1, 0, 50, RunStatus::finished);
  put(1, 1, 60, RunStatus::finished);
  put(2, 0, 999, RunStatus::finished, 2.5);
  return p;
}

}  // namespace gaitsweep::reports::test_fixtures
