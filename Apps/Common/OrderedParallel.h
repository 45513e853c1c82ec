// Runs independent jobs (an experiment's trials) on several threads and hands their results to
// the caller in index order, so that sums, printed lines and JSON are the same bytes whatever
// the number of threads. Each job must own everything it touches: a trial builds its own
// Simulator and cognition, and the framework shares no state between robots.
#pragma once

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

namespace cuefusion::app {

/// Calls run(i) for i in [0, count) on up to `jobs` threads (1: on the calling thread, one
/// after the other) and consume(i, result) on the calling thread in increasing i, each as soon
/// as result i and all before it are done. An exception from run(i) is rethrown on the calling
/// thread when i's turn comes, after the other threads have stopped taking jobs and finished.
template <class Result>
void runInOrder(int count, int jobs, const std::function<Result(int)>& run,
                const std::function<void(int, Result&&)>& consume) {
  if (count <= 0) return;
  if (jobs <= 1) {
    for (int i = 0; i < count; ++i) consume(i, run(i));
    return;
  }
  struct Slot {
    std::optional<Result> result;
    std::exception_ptr error;
    bool done = false;
  };
  std::vector<Slot> slots(static_cast<std::size_t>(count));
  std::mutex mutex;
  std::condition_variable ready;
  int next = 0;
  bool stop = false;
  auto worker = [&] {
    for (;;) {
      int i = 0;
      {
        const std::lock_guard lock(mutex);
        if (stop || next >= count) return;
        i = next++;
      }
      Slot outcome;
      try {
        outcome.result.emplace(run(i));
      } catch (...) {
        outcome.error = std::current_exception();
      }
      {
        const std::lock_guard lock(mutex);
        outcome.done = true;
        if (outcome.error) stop = true;
        slots[static_cast<std::size_t>(i)] = std::move(outcome);
      }
      ready.notify_all();
    }
  };
  std::vector<std::jthread> threads;
  const int started = std::min(jobs, count);
  threads.reserve(static_cast<std::size_t>(started));
  for (int t = 0; t < started; ++t) threads.emplace_back(worker);
  // Stops the workers and waits for them however this function is left.
  struct Finish {
    std::mutex& mutex;
    bool& stop;
    std::vector<std::jthread>& threads;
    ~Finish() {
      {
        const std::lock_guard lock(mutex);
        stop = true;
      }
      threads.clear();
    }
  } finish{mutex, stop, threads};
  for (int i = 0; i < count; ++i) {
    Slot slot;
    {
      std::unique_lock lock(mutex);
      ready.wait(lock, [&] { return slots[static_cast<std::size_t>(i)].done; });
      slot = std::move(slots[static_cast<std::size_t>(i)]);
    }
    if (slot.error) std::rethrow_exception(slot.error);
    consume(i, std::move(*slot.result));
  }
}

}  // namespace cuefusion::app
