// cuefusion experiment table1 / table2 / fig4 / fig5: the MSER-SIFT parameter study of the
// paper's section 4.2 (sigma option, match threshold) evaluated on the rendered test set.
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "Apps/Common/Arguments.h"
#include "Apps/Common/Command.h"
#include "Framework/Error.h"
#include "Modules/Perception/VisionLearning/VisionExperiments.h"

namespace cuefusion::app {
namespace {

nlohmann::json statJson(const vision::Stat& s) { return {{"mean", s.mean}, {"std", s.std}}; }

/// The confusion matrix (%) of a protocol result, as the paper prints it.
nlohmann::json confusionJson(const vision::ProtocolResult& r) {
  return {{"tp_rate", statJson(r.tp_rate)},
          {"tn_rate", statJson(r.tn_rate)},
          {"fn_rate", {{"mean", 1.0 - r.tp_rate.mean}, {"std", r.tp_rate.std}}},
          {"fp_rate", {{"mean", 1.0 - r.tn_rate.mean}, {"std", r.tn_rate.std}}},
          {"test_ms", statJson(r.test_ms)}};
}

void printConfusion(const std::string& title, const vision::ProtocolResult& r, double paper_tp,
                    double paper_tn) {
  std::printf("%s\n", title.c_str());
  std::printf("actual \\ observed |   Obs (paper)   Obs (ours)     | !Obs (paper)  !Obs (ours)\n");
  std::printf("Obs               |   %5.1f         %5.1f ± %4.1f   | %5.1f         %5.1f ± %4.1f\n",
              paper_tp, 100 * r.tp_rate.mean, 100 * r.tp_rate.std, 100 - paper_tp,
              100 * (1 - r.tp_rate.mean), 100 * r.tp_rate.std);
  std::printf("!Obs              |   %5.1f         %5.1f ± %4.1f   | %5.1f         %5.1f ± %4.1f\n",
              100 - paper_tn, 100 * (1 - r.tn_rate.mean), 100 * r.tn_rate.std, paper_tn,
              100 * r.tn_rate.mean, 100 * r.tn_rate.std);
}

struct Common {
  int seed = 1;
  std::filesystem::path learned;
  bool json = false;
  std::string out;
};

Common parseCommon(Arguments& args, const std::vector<std::string>& argv, bool* help,
                   bool with_out = false) {
  args.standard().option("seed", "N", "seed of the test set and the random draws", "1");
  if (with_out) args.option("out", "DIR", "where fig4.csv and fig4.png go", ".");
  *help = !args.parse(argv);
  Common c;
  if (*help) return c;
  c.seed = args.getInt("seed");
  if (c.seed < 0) throw UsageError("--seed must be >= 0");
  c.learned = std::filesystem::path(args.get("config")) / "Learned";
  c.json = args.has("json");
  if (with_out) c.out = args.get("out");
  return c;
}

std::function<void(const std::string&)> logger(const std::string& name) {
  return [name](const std::string& line) { std::cerr << name << ": " << line << "\n"; };
}

/// Table 1 (K sqrt) or 2 (max): trained and tuned like `learn vision`, then tested.
int runSigmaTable(const std::vector<std::string>& argv, bool k_sqrt) {
  const std::string name = k_sqrt ? "experiment table1" : "experiment table2";
  Arguments args(name, k_sqrt ? "Paper Table 1: confusion matrix with sigma = K sqrt(a^2 + b^2) "
                                "(K as learned), tuned on validation, 10 x 200 test images."
                              : "Paper Table 2: confusion matrix with sigma = max(a, b), tuned "
                                "on validation, 10 x 200 test images.");
  bool help = false;
  const Common c = parseCommon(args, argv, &help);
  if (help) return 0;
  vision::ExperimentRun run(static_cast<std::uint64_t>(c.seed), c.learned, logger(name));
  const double k = vision::learnedK(c.learned);
  int threshold = 0;
  auto recognizer = run.trainMser(k_sqrt ? "k_sqrt" : "max_axis", k, &threshold);
  const auto evidence = run.evidence(*recognizer, run.test(), "test");
  const vision::ProtocolResult r = run.protocol(evidence, threshold);
  if (c.json) {
    nlohmann::json j{{"experiment", k_sqrt ? "table1" : "table2"},
                     {"sigma_option", k_sqrt ? "k_sqrt" : "max_axis"},
                     {"threshold", threshold},
                     {"seed", c.seed},
                     {"confusion", confusionJson(r)}};
    if (k_sqrt) j["k"] = k;
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  char title[160];
  if (k_sqrt) {
    std::snprintf(title, sizeof(title),
                  "Table 1: accuracy (%%), sigma = K sqrt(a^2+b^2), K = %.2f "
                  "(paper 1.3), threshold %d",
                  k, threshold);
    printConfusion(title, r, 92.0, 87.3);
  } else {
    std::snprintf(title, sizeof(title), "Table 2: accuracy (%%), sigma = max(a, b), threshold %d",
                  threshold);
    printConfusion(title, r, 93.0, 80.7);
  }
  return 0;
}

int runTable1(const std::vector<std::string>& argv) { return runSigmaTable(argv, true); }
int runTable2(const std::vector<std::string>& argv) { return runSigmaTable(argv, false); }

/// Figure 4: accuracy against the match threshold (validation, as in the paper, and test).
int runFig4(const std::vector<std::string>& argv) {
  const std::string name = "experiment fig4";
  Arguments args(name,
                 "Paper Figure 4: accuracy against the number of matched features (the "
                 "threshold 1-15) for the learned MSER-SIFT database; writes fig4.csv and "
                 "fig4.png (validation set, as in the paper; test set columns too).");
  bool help = false;
  const Common c = parseCommon(args, argv, &help, true);
  if (help) return 0;
  vision::ExperimentRun run(static_cast<std::uint64_t>(c.seed), c.learned, logger(name));
  int chosen = 0;
  auto recognizer = run.loadLearned(vision::Method::mser_sift, &chosen);
  const auto validation = run.evidence(*recognizer, run.validation(), "validation");
  const auto test = run.evidence(*recognizer, run.test(), "test");
  std::vector<vision::Confusion> val_curve, test_curve;
  for (int t = 1; t <= 15; ++t) {
    val_curve.push_back(vision::confusionAt(validation, t));
    test_curve.push_back(vision::confusionAt(test, t));
  }
  std::filesystem::create_directories(c.out);
  const auto csv = std::filesystem::path(c.out) / "fig4.csv";
  {
    std::ofstream f(csv);
    if (!f) throw Error(csv.string() + ": cannot write");
    f << "threshold,validation_tp_rate,validation_tn_rate,validation_accuracy,test_tp_rate,"
         "test_tn_rate,test_accuracy\n";
    for (int t = 1; t <= 15; ++t) {
      const auto& v = val_curve[static_cast<std::size_t>(t - 1)];
      const auto& s = test_curve[static_cast<std::size_t>(t - 1)];
      f << t << "," << v.tpRate() << "," << v.tnRate() << "," << v.accuracy() << "," << s.tpRate()
        << "," << s.tnRate() << "," << s.accuracy() << "\n";
    }
  }
  const auto png = std::filesystem::path(c.out) / "fig4.png";
  vision::plotThresholdCurve(val_curve, chosen, png);
  if (c.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (int t = 1; t <= 15; ++t) {
      const auto& v = val_curve[static_cast<std::size_t>(t - 1)];
      const auto& s = test_curve[static_cast<std::size_t>(t - 1)];
      rows.push_back({{"threshold", t},
                      {"validation", {{"tp_rate", v.tpRate()}, {"tn_rate", v.tnRate()}}},
                      {"test", {{"tp_rate", s.tpRate()}, {"tn_rate", s.tnRate()}}}});
    }
    std::cout << nlohmann::json{{"experiment", "fig4"},
                                {"chosen_threshold", chosen},
                                {"csv", csv.string()},
                                {"png", png.string()},
                                {"curve", rows}}
                     .dump(2)
              << "\n";
    return 0;
  }
  std::printf("Figure 4: accuracy (%%) against the match threshold (paper: best at 5)\n");
  std::printf("threshold | validation TP  TN   mean | test TP  TN   mean\n");
  for (int t = 1; t <= 15; ++t) {
    const auto& v = val_curve[static_cast<std::size_t>(t - 1)];
    const auto& s = test_curve[static_cast<std::size_t>(t - 1)];
    std::printf("%9d%s| %13.1f %5.1f %5.1f | %7.1f %5.1f %5.1f\n", t, t == chosen ? "*" : " ",
                100 * v.tpRate(), 100 * v.tnRate(), 100 * v.accuracy(), 100 * s.tpRate(),
                100 * s.tnRate(), 100 * s.accuracy());
  }
  std::printf("* learned threshold; wrote %s and %s\n", csv.string().c_str(), png.string().c_str());
  return 0;
}

/// Figure 5: the confusion matrix at the learned threshold on the test protocol.
int runFig5(const std::vector<std::string>& argv) {
  const std::string name = "experiment fig5";
  Arguments args(name,
                 "Paper Figure 5: confusion matrix of the learned MSER-SIFT database at its "
                 "learned threshold (paper: 5), 10 x 200 of 300 test images.");
  bool help = false;
  const Common c = parseCommon(args, argv, &help);
  if (help) return 0;
  vision::ExperimentRun run(static_cast<std::uint64_t>(c.seed), c.learned, logger(name));
  int chosen = 0;
  auto recognizer = run.loadLearned(vision::Method::mser_sift, &chosen);
  const auto evidence = run.evidence(*recognizer, run.test(), "test");
  const vision::ProtocolResult r = run.protocol(evidence, chosen);
  if (c.json) {
    std::cout << nlohmann::json{{"experiment", "fig5"},
                                {"threshold", chosen},
                                {"seed", c.seed},
                                {"confusion", confusionJson(r)}}
                     .dump(2)
              << "\n";
    return 0;
  }
  printConfusion("Figure 5: accuracy (%) at the learned threshold " + std::to_string(chosen) +
                     " (paper: 5 matched features)",
                 r, 85.0, 87.0);
  return 0;
}

}  // namespace
}  // namespace cuefusion::app

CUEFUSION_COMMAND(ExperimentTable1, "experiment table1",
                  "paper Table 1: MSER-SIFT confusion with sigma = K sqrt(a^2+b^2)",
                  cuefusion::app::runTable1)
CUEFUSION_COMMAND(ExperimentTable2, "experiment table2",
                  "paper Table 2: MSER-SIFT confusion with sigma = max(a, b)",
                  cuefusion::app::runTable2)
CUEFUSION_COMMAND(ExperimentFig4, "experiment fig4",
                  "paper Figure 4: accuracy against the match threshold (CSV + PNG)",
                  cuefusion::app::runFig4)
CUEFUSION_COMMAND(ExperimentFig5, "experiment fig5",
                  "paper Figure 5: confusion at the learned match threshold",
                  cuefusion::app::runFig5)
