// cuefusion experiment table3 / table4: MSER-SIFT against full SIFT and FERN (paper Tables 3
// and 4) on 300 rendered test images, 200 drawn at random, 10 repeats.
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Modules/Perception/VisionLearning/VisionExperiments.h"

namespace cuefusion::app {
namespace {

struct MethodResult {
  vision::Method method;
  int threshold = 0;
  vision::ProtocolResult test;
  vision::Stat train_ms;
};

nlohmann::json statJson(const vision::Stat& s) { return {{"mean", s.mean}, {"std", s.std}}; }

std::string pm(double mean, double std, double scale, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof(buffer), "%.*f ± %.*f", precision, mean * scale, precision,
                std::abs(std) * scale);
  return buffer;
}

int runMethods(const std::vector<std::string>& argv, bool table3) {
  const std::string name = table3 ? "experiment table3" : "experiment table4";
  Arguments args(name, table3 ? "Paper Table 3: test and training time per image, MSER-SIFT vs "
                                "SIFT vs FERN (learned models from Config/Learned)."
                              : "Paper Table 4: accuracy (TP and TN rates, mean ± std over 10 "
                                "draws of 200 of 300 test images), MSER-SIFT vs SIFT vs FERN.");
  args.standard()
      .option("seed", "N", "seed of the test set and the random draws", "1")
      .option("train-images", "N", "training images timed one by one per method", "10");
  if (!args.parse(argv)) return 0;
  const int seed = args.getInt("seed");
  if (seed < 0) throw UsageError(name + ": --seed must be >= 0");
  const int train_images = args.getInt("train-images");
  if (train_images < 1) throw UsageError(name + ": --train-images must be >= 1");
  const std::filesystem::path learned = std::filesystem::path(args.get("config")) / "Learned";
  vision::ExperimentRun run(
      static_cast<std::uint64_t>(seed), learned,
      [&name](const std::string& line) { std::cerr << name << ": " << line << "\n"; });
  std::vector<MethodResult> results;
  for (vision::Method m : {vision::Method::mser_sift, vision::Method::sift, vision::Method::fern}) {
    MethodResult r{m, 0, {}, {}};
    auto recognizer = run.loadLearned(m, &r.threshold);
    const auto evidence = run.evidence(*recognizer, run.test(), "test " + vision::toString(m));
    r.test = run.protocol(evidence, r.threshold);
    r.train_ms = run.trainingTime(m, train_images);
    results.push_back(r);
  }
  if (args.has("json")) {
    nlohmann::json methods;
    for (const MethodResult& r : results)
      methods[vision::toString(r.method)] = {{"tp_rate", statJson(r.test.tp_rate)},
                                             {"tn_rate", statJson(r.test.tn_rate)},
                                             {"test_ms", statJson(r.test.test_ms)},
                                             {"train_ms", statJson(r.train_ms)},
                                             {"threshold", r.threshold}};
    std::cout << nlohmann::json{{"experiment", table3 ? "table3" : "table4"},
                                {"seed", seed},
                                {"test_images", 300},
                                {"drawn", 200},
                                {"repeats", 10},
                                {"methods", methods}}
                     .dump(2)
              << "\n";
    return 0;
  }
  const char* labels[] = {"MSER-SIFT", "SIFT", "FERN"};
  if (table3) {
    const char* paper_test[] = {"121.4 ± 35.3 ms", "413.2 ± 72.1 ms", "40.7 ± 14.8 ms"};
    const char* paper_train[] = {"86.5 ± 13.5 ms", "153.7 ± 16.7 ms", "26.5 ± 0.3 s"};
    std::printf("Table 3: time per image (ours: this machine, one thread)\n");
    std::printf("%-10s | %-18s %-18s | %-18s %-18s\n", "method", "test (paper)", "test (ours)",
                "train (paper)", "train (ours)");
    for (std::size_t i = 0; i < results.size(); ++i)
      std::printf(
          "%-10s | %-18s %-18s | %-18s %-18s\n", labels[i], paper_test[i],
          (pm(results[i].test.test_ms.mean, results[i].test.test_ms.std, 1, 1) + " ms").c_str(),
          paper_train[i],
          (pm(results[i].train_ms.mean, results[i].train_ms.std, 1, 1) + " ms").c_str());
    std::printf("MSER-SIFT test speed-up over SIFT: paper %.2fx, ours %.2fx\n", 413.2 / 121.4,
                results[1].test.test_ms.mean / std::max(1e-9, results[0].test.test_ms.mean));
  } else {
    const char* paper_tp[] = {"86.8 ± 6.14", "64.6 ± 3.03", "85.6 ± 4.20"};
    const char* paper_tn[] = {"87.2 ± 1.75", "81.5 ± 4.7", "67.8 ± 4.47"};
    std::printf("Table 4: accuracy (%%), 10 draws of 200 of 300 test images\n");
    std::printf("%-10s | %-14s %-14s | %-14s %-14s | threshold\n", "method", "Obs|Obs paper",
                "Obs|Obs ours", "!Obs|!Obs paper", "!Obs|!Obs ours");
    for (std::size_t i = 0; i < results.size(); ++i)
      std::printf("%-10s | %-14s %-14s | %-14s %-14s | %d\n", labels[i], paper_tp[i],
                  pm(results[i].test.tp_rate.mean, results[i].test.tp_rate.std, 100, 1).c_str(),
                  paper_tn[i],
                  pm(results[i].test.tn_rate.mean, results[i].test.tn_rate.std, 100, 1).c_str(),
                  results[i].threshold);
  }
  return 0;
}

int runTable3(const std::vector<std::string>& argv) { return runMethods(argv, true); }
int runTable4(const std::vector<std::string>& argv) { return runMethods(argv, false); }

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentTable3, "experiment table3",
                  "paper Table 3: test/training time per image, MSER-SIFT vs SIFT vs FERN",
                  cuefusion::app::runTable3)
CUEFUSION_COMMAND(ExperimentTable4, "experiment table4",
                  "paper Table 4: recognition accuracy, MSER-SIFT vs SIFT vs FERN",
                  cuefusion::app::runTable4)
