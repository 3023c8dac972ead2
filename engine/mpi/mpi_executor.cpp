#include "engine/mpi/mpi_executor.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <list>
#include <stdexcept>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "engine/run_result_json.hpp"
#include "engine/scenario_json.hpp"

namespace gaitsweep::engine::mpi {
namespace {

enum Tag : int { kHello = 1, kTask = 2, kResult = 3, kStop = 4 };

void send(const std::string& text, int to, Tag tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

// Chunks go out without blocking: a blocking send of a message past the eager limit waits, spinning, until
// the busy worker posts its receive. Each buffer lives until its send completes.
class PendingSends {
 public:
  void send(std::string text, int to, Tag tag) {
    sends_.push_back({std::move(text), MPI_REQUEST_NULL});
    Send& s = sends_.back();
    MPI_Isend(s.text.data(), static_cast<int>(s.text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD, &s.request);
  }
  void collect() {  // frees the completed ones
    for (auto it = sends_.begin(); it != sends_.end();) {
      int done = 0;
      MPI_Test(&it->request, &done, MPI_STATUS_IGNORE);
      it = done ? sends_.erase(it) : std::next(it);
    }
  }
  ~PendingSends() {
    for (Send& s : sends_) MPI_Wait(&s.request, MPI_STATUS_IGNORE);
  }

 private:
  struct Send {
    std::string text;
    MPI_Request request;
  };
  std::list<Send> sends_;
};

// Receives one message from `from` (or MPI_ANY_SOURCE) with `tag` (or MPI_ANY_TAG); its text and envelope.
// Waits politely: MPI_Probe spins a core at 100 %, which on a node that also runs workers steals a core from
// them; polling with a sleep of at most 1 ms costs nothing against runs of tenths of seconds.
std::string receive(int from, int tag, MPI_Status& status, PendingSends* sends = nullptr) {
  int ready = 0;
  for (long pause_us = 20;; pause_us = std::min(pause_us * 2, 1000L)) {
    MPI_Iprobe(from, tag, MPI_COMM_WORLD, &ready, &status);
    if (ready) break;
    if (sends) sends->collect();
    std::this_thread::sleep_for(std::chrono::microseconds(pause_us));
  }
  int count = 0;
  MPI_Get_count(&status, MPI_CHAR, &count);
  std::string text(static_cast<std::size_t>(count), '\0');
  MPI_Recv(text.data(), count, MPI_CHAR, status.MPI_SOURCE, status.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

}  // namespace

Session::Session() {
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
}

Session::~Session() {
  MPI_Finalize();
}

MpiExecutor::MpiExecutor(const Session& session, const sim::A1Model& model, int local_threads)
    : worker_threads_(static_cast<std::size_t>(session.size() - 1), 1), local_(model, local_threads) {
  for (int k = 1; k < session.size(); ++k) {
    MPI_Status status;
    const nlohmann::json hello = nlohmann::json::parse(receive(MPI_ANY_SOURCE, kHello, status));
    worker_threads_[static_cast<std::size_t>(status.MPI_SOURCE - 1)] =
        std::max(1, hello.at("threads").get<int>());
  }
}

MpiExecutor::~MpiExecutor() {
  for (std::size_t w = 0; w < worker_threads_.size(); ++w) send("", static_cast<int>(w + 1), kStop);
}

int MpiExecutor::workers() const {
  if (worker_threads_.empty()) return local_.workers();
  int n = 0;
  for (const int t : worker_threads_) n += t;
  return n;
}

std::vector<std::optional<RunResult>> MpiExecutor::run(const std::vector<Scenario>& batch,
                                                       const std::atomic<bool>* stop) {
  if (worker_threads_.empty()) return local_.run(batch, stop);
  std::vector<std::optional<RunResult>> out(batch.size());
  std::size_t next = 0;
  int outstanding = 0;
  PendingSends sends;
  // A chunk of as many runs as the worker has threads: {"runs": [[batch index, scenario], ...]}.
  auto send_chunk = [&](int rank) {
    if (next >= batch.size() || (stop && stop->load())) return;
    const std::size_t k = std::min(batch.size() - next, static_cast<std::size_t>(worker_threads_[rank - 1]));
    nlohmann::json runs = nlohmann::json::array();
    for (std::size_t i = next; i < next + k; ++i) runs.push_back({i, to_json(batch[i])});
    next += k;
    std::string text = runs.dump();
    ++outstanding;
    ++traffic_.messages;
    traffic_.bytes += text.size();
    sends.send(std::move(text), rank, kTask);
  };
  for (int slot = 0; slot < 2; ++slot)
    for (std::size_t w = 0; w < worker_threads_.size(); ++w) send_chunk(static_cast<int>(w + 1));
  while (outstanding > 0) {
    MPI_Status status;
    const std::string text = receive(MPI_ANY_SOURCE, kResult, status, &sends);
    --outstanding;
    ++traffic_.messages;
    traffic_.bytes += text.size();
    for (const nlohmann::json& r : nlohmann::json::parse(text)) {
      const std::size_t i = r.at(0).get<std::size_t>();
      out.at(i) = run_result_from_json(r.at(1), "MPI result");
      ++traffic_.runs;
    }
    send_chunk(status.MPI_SOURCE);
  }
  return out;
}

void serve(const Session& /*MPI is initialised*/, const sim::A1Model& model, int threads) {
  LocalExecutor local(model, threads);
  send(nlohmann::json{{"threads", local.workers()}}.dump(), 0, kHello);
  while (true) {
    MPI_Status status;
    const std::string text = receive(0, MPI_ANY_TAG, status);
    if (status.MPI_TAG == kStop) return;
    const nlohmann::json runs = nlohmann::json::parse(text);
    std::vector<Scenario> scenarios(runs.size());
    for (std::size_t k = 0; k < runs.size(); ++k)
      apply_scenario_json(scenarios[k], runs[k].at(1), "MPI task");
    const std::vector<std::optional<RunResult>> results = local.run(scenarios, nullptr);
    nlohmann::json reply = nlohmann::json::array();
    for (std::size_t k = 0; k < runs.size(); ++k)
      reply.push_back({runs[k].at(0), to_json(results[k].value())});
    send(reply.dump(), 0, kResult);
  }
}

}  // namespace gaitsweep::engine::mpi
