// Parameter loading, the search order and config errors with file, line and key.
#include <gtest/gtest.h>

#include "Framework/Cognition.h"
#include "Framework/Error.h"
#include "Framework/Parameters.h"
#include "Tests/Framework/ToyModules.h"
#include "Tests/Support/TempConfig.h"

namespace cuefusion {
namespace {

using test::TempConfig;

ToyParameters load(const std::string& yaml, const std::string& file = "test.yaml") {
  ToyParameters p;
  ParameterReader::read(YAML::Load(yaml), file, p);
  return p;
}

ConfigError loadError(const std::string& yaml) {
  try {
    load(yaml);
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no error for: " << yaml;
  return ConfigError("", 0, "", "");
}

TEST(Parameters, DefaultsComeFromCode) {
  const ToyParameters p = load("");
  EXPECT_DOUBLE_EQ(p.gain, 1.5);
  EXPECT_EQ(p.offset, 3);
  EXPECT_EQ(p.weights, (std::vector<double>{1.0, 2.0}));
}

TEST(Parameters, ReadsEveryKindOfField) {
  const ToyParameters p = load(
      "gain: 2.5\noffset: -4\nenabled: false\nlabel: hello\nweights: [3, 4.5]\n"
      "limits: {low_m: 0.25, high_m: 2}\n");
  EXPECT_DOUBLE_EQ(p.gain, 2.5);
  EXPECT_EQ(p.offset, -4);
  EXPECT_FALSE(p.enabled);
  EXPECT_EQ(p.label, "hello");
  EXPECT_EQ(p.weights, (std::vector<double>{3.0, 4.5}));
  EXPECT_DOUBLE_EQ(p.limits.low_m, 0.25);
  EXPECT_DOUBLE_EQ(p.limits.high_m, 2.0);
}

TEST(Parameters, UnknownKeyNamesFileLineKeyAndTheValidKeys) {
  const ConfigError e = loadError("gain: 2\nofset: 4\n");
  EXPECT_EQ(e.file(), "test.yaml");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "ofset");
  const std::string what = e.what();
  EXPECT_NE(what.find("test.yaml:2: key 'ofset': unknown key"), std::string::npos) << what;
  EXPECT_NE(what.find("offset"), std::string::npos) << what;
}

TEST(Parameters, UnknownNestedKeyIsQualified) {
  const ConfigError e = loadError("limits:\n  low_m: 1\n  hihg_m: 2\n");
  EXPECT_EQ(e.line(), 3);
  EXPECT_EQ(e.key(), "limits.hihg_m");
}

TEST(Parameters, WrongTypeNamesKeyAndValue) {
  const ConfigError e = loadError("gain: 1\noffset: 2.5\n");
  EXPECT_EQ(e.line(), 2);
  EXPECT_EQ(e.key(), "offset");
  EXPECT_NE(std::string(e.what()).find("expected an integer, got '2.5'"), std::string::npos);
  EXPECT_EQ(loadError("gain: fast\n").key(), "gain");
  EXPECT_EQ(loadError("enabled: 7\n").key(), "enabled");
  EXPECT_EQ(loadError("weights: 3\n").key(), "weights");
}

TEST(Parameters, MalformedFileNamesFileAndLine) {
  TempConfig config;
  const auto file = config.write("Default/ZetaProducer.yaml", "gain: 1\n  offset: [1, 2\n");
  try {
    loadYamlFile(file.string());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_GT(e.line(), 0);
  }
}

TEST(Parameters, WriterRoundTrips) {
  ToyParameters p = load("gain: 0.1\nweights: [0.3]\nlabel: x y\n");
  ToyParameters q = load(ParameterWriter::toYaml(p));
  EXPECT_EQ(q.gain, p.gain);
  EXPECT_EQ(q.weights, p.weights);
  EXPECT_EQ(q.label, p.label);
  EXPECT_EQ(ParameterWriter::toYaml(q), ParameterWriter::toYaml(p));
}

TEST(Parameters, SearchOrderIsRobotThenScenarioThenDefault) {
  TempConfig config;
  config.write("Default/modules.yaml", "boundary: [FrameInfo]\nproviders:\n  ToyA: ZetaProducer\n");
  config.write("Scenarios/s/modules.yaml", "");
  config.write("Default/ZetaProducer.yaml", "offset: 1\n");
  config.write("Scenarios/s/ZetaProducer.yaml", "offset: 2\n");
  config.write("Robots/r/ZetaProducer.yaml", "offset: 3\n");
  auto offsetFor = [&](const std::string& scenario, const std::string& robot) {
    Cognition cognition(config.paths(scenario, robot));
    cognition.runCycle();
    return cognition.blackboard().get<ToyA>().value;
  };
  EXPECT_EQ(offsetFor("", ""), 1);
  EXPECT_EQ(offsetFor("s", ""), 2);
  EXPECT_EQ(offsetFor("s", "r"), 3);
  EXPECT_EQ(offsetFor("", "r"), 3);
}

TEST(Parameters, ModuleWithoutFileKeepsCodeDefaults) {
  TempConfig config;
  config.write("Default/modules.yaml", "boundary: [FrameInfo]\nproviders:\n  ToyA: ZetaProducer\n");
  Cognition cognition(config.paths());
  cognition.runCycle();
  EXPECT_EQ(cognition.blackboard().get<ToyA>().value, 3);
  EXPECT_EQ(cognition.parameterFiles(), std::vector<std::string>{""});
}

TEST(Parameters, ErrorInAModulesFileStopsCognitionWithFileLineKey) {
  TempConfig config;
  config.write("Default/modules.yaml", "boundary: [FrameInfo]\nproviders:\n  ToyA: ZetaProducer\n");
  const auto file = config.write("Default/ZetaProducer.yaml", "offset: 1\nbogus: 2\n");
  try {
    Cognition cognition(config.paths());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.file(), file.string());
    EXPECT_EQ(e.line(), 2);
    EXPECT_EQ(e.key(), "bogus");
  }
}

TEST(Parameters, ModulesFileRejectsUnknownTopLevelKeys) {
  TempConfig config;
  config.write("Default/modules.yaml", "provider:\n  ToyA: ZetaProducer\n");
  try {
    Cognition cognition(config.paths());
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(e.key(), "provider");
    EXPECT_EQ(e.line(), 1);
  }
}

}  // namespace
}  // namespace cuefusion
