// Framework overhead: one cognition cycle of 30 trivial chained modules against 30 direct
// calls of an empty update (the ratio should be close to 1; both are nanoseconds next to a
// 33 ms cycle).
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <chrono>
#include <filesystem>
#include <fstream>

#include "Framework/Cognition.h"
#include "Framework/ModuleRegistry.h"

namespace cuefusion {

/// Trivial representation/module pairs; module N requires representation N-1.
#define BENCH_STAGE(N, PREV)                                 \
  struct BenchRep##N {                                       \
    int value = 0;                                           \
  };                                                         \
  CUEFUSION_REPRESENTATION(BenchRep##N);                     \
  class BenchModule##N : public Module<> {                   \
   public:                                                   \
    Requires<BenchRep##PREV> in{this};                       \
    Provides<BenchRep##N> out{this};                         \
    void update(BenchRep##N& o) { o.value = in->value + 1; } \
  };                                                         \
  CUEFUSION_MODULE(BenchModule##N, "Bench")

struct BenchRep0 {
  int value = 0;
};
CUEFUSION_REPRESENTATION(BenchRep0);
class BenchModule0 : public Module<> {
 public:
  Provides<BenchRep0> out{this};
  void update(BenchRep0& o) { o.value = 1; }
};
CUEFUSION_MODULE(BenchModule0, "Bench")
BENCH_STAGE(1, 0);
BENCH_STAGE(2, 1);
BENCH_STAGE(3, 2);
BENCH_STAGE(4, 3);
BENCH_STAGE(5, 4);
BENCH_STAGE(6, 5);
BENCH_STAGE(7, 6);
BENCH_STAGE(8, 7);
BENCH_STAGE(9, 8);
BENCH_STAGE(10, 9);
BENCH_STAGE(11, 10);
BENCH_STAGE(12, 11);
BENCH_STAGE(13, 12);
BENCH_STAGE(14, 13);
BENCH_STAGE(15, 14);
BENCH_STAGE(16, 15);
BENCH_STAGE(17, 16);
BENCH_STAGE(18, 17);
BENCH_STAGE(19, 18);
BENCH_STAGE(20, 19);
BENCH_STAGE(21, 20);
BENCH_STAGE(22, 21);
BENCH_STAGE(23, 22);
BENCH_STAGE(24, 23);
BENCH_STAGE(25, 24);
BENCH_STAGE(26, 25);
BENCH_STAGE(27, 26);
BENCH_STAGE(28, 27);
BENCH_STAGE(29, 28);

namespace {

constexpr int kModules = 30;

std::filesystem::path writeConfig() {
  auto root =
      std::filesystem::temp_directory_path() / ("cuefusion-bench-" + std::to_string(getpid()));
  std::filesystem::create_directories(root / "Default");
  std::ofstream(root / "Default" / "modules.yaml") << "providers:\n  BenchRep29: BenchModule29\n";
  return root;
}

/// The baseline: the same 30 modules' update calls made directly, through ModuleBase outputs
/// (one std::function call each, as the framework does), without the scheduler around them.
void BM_DirectUpdates(benchmark::State& state) {
  const auto root = writeConfig();
  Cognition cognition(ConfigPaths{root, "", ""});
  std::vector<std::pair<const ModuleBase::Output*, void*>> calls;
  for (const auto& entry : cognition.schedule().modules)
    for (const auto* output : entry.outputs)
      calls.emplace_back(output, cognition.blackboard().slot(*output->type).current.get());
  for (auto _ : state) {
    for (const auto& [output, value] : calls) output->update(value);
    benchmark::ClobberMemory();
  }
  std::filesystem::remove_all(root);
}

void BM_SchedulerCycle(benchmark::State& state) {
  const auto root = writeConfig();
  Cognition cognition(ConfigPaths{root, "", ""});
  cognition.setTimingEnabled(state.range(0) != 0);
  if (cognition.order().size() != kModules) state.SkipWithError("wrong module count");
  for (auto _ : state) {
    cognition.runCycle();
    benchmark::ClobberMemory();
  }
  std::filesystem::remove_all(root);
}

/// Both in one benchmark so the ratio comes from one run: cycle time / direct-call time.
void BM_SchedulerOverheadRatio(benchmark::State& state) {
  const auto root = writeConfig();
  Cognition cognition(ConfigPaths{root, "", ""});
  cognition.setTimingEnabled(state.range(0) != 0);
  std::vector<std::pair<const ModuleBase::Output*, void*>> calls;
  for (const auto& entry : cognition.schedule().modules)
    for (const auto* output : entry.outputs)
      calls.emplace_back(output, cognition.blackboard().slot(*output->type).current.get());
  using Clock = std::chrono::steady_clock;
  double direct_ns = 0;
  double cycle_ns = 0;
  constexpr int kRepeats = 2000;
  for (auto _ : state) {
    auto t0 = Clock::now();
    for (int i = 0; i < kRepeats; ++i) {
      for (const auto& [output, value] : calls) output->update(value);
      benchmark::ClobberMemory();
    }
    auto t1 = Clock::now();
    for (int i = 0; i < kRepeats; ++i) {
      cognition.runCycle();
      benchmark::ClobberMemory();
    }
    auto t2 = Clock::now();
    direct_ns += std::chrono::duration<double, std::nano>(t1 - t0).count();
    cycle_ns += std::chrono::duration<double, std::nano>(t2 - t1).count();
  }
  const double cycles = static_cast<double>(state.iterations()) * kRepeats;
  state.counters["direct_ns_per_cycle"] = direct_ns / cycles;
  state.counters["framework_ns_per_cycle"] = cycle_ns / cycles;
  state.counters["ratio"] = cycle_ns / direct_ns;
  state.counters["share_of_33ms_cycle"] = (cycle_ns / cycles) / 33.3e6;
  std::filesystem::remove_all(root);
}

}  // namespace

BENCHMARK(BM_DirectUpdates);
BENCHMARK(BM_SchedulerCycle)->ArgName("timing")->Arg(0)->Arg(1);
BENCHMARK(BM_SchedulerOverheadRatio)->ArgName("timing")->Arg(0)->Arg(1);

}  // namespace cuefusion

BENCHMARK_MAIN();
