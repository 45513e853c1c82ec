#include "Modules/Modeling/ErrorModels/SchemeErrorModels.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>

#include "Framework/Error.h"
#include "Framework/Parameters.h"

namespace cuefusion {
namespace {

constexpr double deg = std::numbers::pi / 180.0;

PolynomialErrorModel constantModel(double error) {
  PolynomialErrorModel m;
  m.degree = 0;
  m.coefficients = {error};
  m.mean_abs_error = error;
  return m;
}

/// Reads YAML values with errors that name the file, line and full key.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  YAML::Node child(const YAML::Node& parent, const std::string& key, const std::string& path,
                   bool required = true) const {
    const YAML::Node node = parent[key];
    if (!node && required)
      throw ConfigError(file_, parent.Mark().line + 1, path + key, "missing key");
    return node;
  }
  double number(const YAML::Node& parent, const std::string& key, const std::string& path) const {
    const YAML::Node node = child(parent, key, path);
    double value = 0.0;
    try {
      if (!node.IsScalar()) throw YAML::Exception(node.Mark(), "not a scalar");
      value = node.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file_, node.Mark().line + 1, path + key, "expected a number");
    }
    if (!std::isfinite(value))
      throw ConfigError(file_, node.Mark().line + 1, path + key,
                        "expected a finite number, got '" + node.Scalar() + "'");
    return value;
  }
  void range(const YAML::Node& parent, const std::string& key, const std::string& path, double& lo,
             double& hi) const {
    const YAML::Node node = child(parent, key, path);
    if (!node.IsSequence() || node.size() != 2)
      throw ConfigError(file_, node.Mark().line + 1, path + key, "expected [min, max]");
    lo = element(node, 0, path + key);
    hi = element(node, 1, path + key);
    if (lo > hi)
      throw ConfigError(file_, node.Mark().line + 1, path + key, "min is greater than max");
  }
  double element(const YAML::Node& seq, std::size_t i, const std::string& key) const {
    try {
      const double v = seq[i].as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {
    }
    throw ConfigError(file_, seq[i].Mark().line + 1, key + "[" + std::to_string(i) + "]",
                      "expected a finite number");
  }
  void onlyKeys(const YAML::Node& node, const std::vector<std::string>& keys,
                const std::string& path) const {
    if (!node.IsMap()) throw ConfigError(file_, node.Mark().line + 1, path, "expected a mapping");
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      if (std::find(keys.begin(), keys.end(), key) != keys.end()) continue;
      std::string valid;
      for (const auto& k : keys) valid += (valid.empty() ? "" : ", ") + k;
      throw ConfigError(file_, entry.first.Mark().line + 1, path + key,
                        "unknown key (valid keys: " + valid + ")");
    }
  }

  PolynomialErrorModel model(const YAML::Node& node, const std::string& path) const {
    onlyKeys(node,
             {"degree", "coefficients", "offset", "distance_range_m", "bearing_range_rad",
              "min_error", "fit"},
             path);
    PolynomialErrorModel m;
    const YAML::Node degree = child(node, "degree", path);
    try {
      m.degree = degree.as<int>();
    } catch (const YAML::Exception&) {
      throw ConfigError(file_, degree.Mark().line + 1, path + "degree", "expected an integer");
    }
    if (m.degree < 0 || m.degree > 4)
      throw ConfigError(file_, degree.Mark().line + 1, path + "degree",
                        "expected 0..4, got " + std::to_string(m.degree));
    const YAML::Node coefficients = child(node, "coefficients", path);
    if (!coefficients.IsSequence() ||
        static_cast<int>(coefficients.size()) != monomialCount(m.degree))
      throw ConfigError(file_, coefficients.Mark().line + 1, path + "coefficients",
                        "expected a list of " + std::to_string(monomialCount(m.degree)) +
                            " numbers for degree " + std::to_string(m.degree));
    m.coefficients.clear();
    for (std::size_t i = 0; i < coefficients.size(); ++i)
      m.coefficients.push_back(element(coefficients, i, path + "coefficients"));
    m.offset = number(node, "offset", path);
    range(node, "distance_range_m", path, m.distance_min_m, m.distance_max_m);
    range(node, "bearing_range_rad", path, m.bearing_min_rad, m.bearing_max_rad);
    m.min_error = number(node, "min_error", path);
    if (m.min_error <= 0.0)
      throw ConfigError(file_, node["min_error"].Mark().line + 1, path + "min_error",
                        "expected a positive number");
    if (const YAML::Node fit = child(node, "fit", path, false)) {
      const std::string fit_path = path + "fit.";
      onlyKeys(fit, {"train_rmse", "validation_rmse", "mean_abs_error", "samples", "outliers"},
               fit_path);
      m.train_rmse = number(fit, "train_rmse", fit_path);
      m.validation_rmse = number(fit, "validation_rmse", fit_path);
      m.mean_abs_error = number(fit, "mean_abs_error", fit_path);
      m.samples = static_cast<int>(number(fit, "samples", fit_path));
      if (fit["outliers"]) m.outliers = static_cast<int>(number(fit, "outliers", fit_path));
    }
    return m;
  }

 private:
  std::string file_;
};

void emitModel(YAML::Emitter& out, const PolynomialErrorModel& m) {
  out << YAML::BeginMap;
  out << YAML::Key << "degree" << YAML::Value << m.degree;
  out << YAML::Key << "coefficients" << YAML::Value << YAML::Flow << m.coefficients;
  out << YAML::Key << "offset" << YAML::Value << m.offset;
  out << YAML::Key << "distance_range_m" << YAML::Value << YAML::Flow
      << std::vector<double>{m.distance_min_m, m.distance_max_m};
  out << YAML::Key << "bearing_range_rad" << YAML::Value << YAML::Flow
      << std::vector<double>{m.bearing_min_rad, m.bearing_max_rad};
  out << YAML::Key << "min_error" << YAML::Value << m.min_error;
  out << YAML::Key << "fit" << YAML::Value << YAML::BeginMap;
  out << YAML::Key << "train_rmse" << YAML::Value << m.train_rmse;
  out << YAML::Key << "validation_rmse" << YAML::Value << m.validation_rmse;
  out << YAML::Key << "mean_abs_error" << YAML::Value << m.mean_abs_error;
  out << YAML::Key << "samples" << YAML::Value << m.samples;
  out << YAML::Key << "outliers" << YAML::Value << m.outliers;
  out << YAML::EndMap << YAML::EndMap;
}

}  // namespace

const char* schemeName(Scheme scheme) {
  switch (scheme) {
    case Scheme::us:
      return "us";
    case Scheme::vc:
      return "vc";
    case Scheme::vm:
      return "vm";
  }
  return "?";
}

unsigned schemeBit(Scheme scheme) {
  switch (scheme) {
    case Scheme::us:
      return scheme_us;
    case Scheme::vc:
      return scheme_vc;
    case Scheme::vm:
      return scheme_vm;
  }
  return 0U;
}

SchemeErrorModels SchemeErrorModels::paperDefaults() {
  SchemeErrorModels models;
  models[Scheme::us].distance = constantModel(0.065);
  models[Scheme::vc].distance = constantModel(0.175);
  models[Scheme::vc].bearing = constantModel(8.5 * deg);
  models[Scheme::vm].distance = constantModel(0.874);
  models[Scheme::vm].bearing = constantModel(1.8 * deg);
  models.provenance["source"] = "paper Table 5 (constant models)";
  return models;
}

SchemeErrorModels loadErrorModels(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  const Reader reader(path);
  if (!root || !root.IsMap()) throw ConfigError(path, 1, "", "expected a mapping");
  reader.onlyKeys(root, {"provenance", "schemes"}, "");
  SchemeErrorModels models;
  if (const YAML::Node provenance = root["provenance"]) {
    if (!provenance.IsMap())
      throw ConfigError(path, provenance.Mark().line + 1, "provenance", "expected a mapping");
    for (const auto& entry : provenance)
      models.provenance[entry.first.as<std::string>()] = entry.second.as<std::string>();
  }
  const YAML::Node schemes = reader.child(root, "schemes", "");
  reader.onlyKeys(schemes, {"us", "vc", "vm"}, "schemes.");
  for (Scheme s : all_schemes) {
    const std::string key = schemeName(s);
    const std::string prefix = "schemes." + key + ".";
    const YAML::Node node = reader.child(schemes, key, "schemes.");
    reader.onlyKeys(node, {"distance", "bearing"}, prefix);
    models[s].distance = reader.model(reader.child(node, "distance", prefix), prefix + "distance.");
    if (const YAML::Node bearing = node["bearing"]; bearing && !bearing.IsNull())
      models[s].bearing = reader.model(bearing, prefix + "bearing.");
    else if (s != Scheme::us)
      throw ConfigError(path, node.Mark().line + 1, prefix + "bearing",
                        "missing key (vision schemes measure a bearing)");
  }
  return models;
}

std::string errorModelsYaml(const SchemeErrorModels& models) {
  YAML::Emitter out;
  out.SetDoublePrecision(10);
  out << YAML::BeginMap;
  out << YAML::Key << "provenance" << YAML::Value << YAML::BeginMap;
  for (const auto& [k, v] : models.provenance) out << YAML::Key << k << YAML::Value << v;
  out << YAML::EndMap;
  out << YAML::Key << "schemes" << YAML::Value << YAML::BeginMap;
  for (Scheme s : all_schemes) {
    out << YAML::Key << schemeName(s) << YAML::Value << YAML::BeginMap;
    out << YAML::Key << "distance" << YAML::Value;
    emitModel(out, models[s].distance);
    if (models[s].bearing) {
      out << YAML::Key << "bearing" << YAML::Value;
      emitModel(out, *models[s].bearing);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void saveErrorModels(const std::string& path, const SchemeErrorModels& models) {
  std::ofstream file(path);
  if (!file) throw Error("cannot write " + path);
  file << "# Learned by `cuefusion learn error-models`: expected absolute error of each scheme's\n"
          "# distance (m) and bearing (rad) as a polynomial in the measured (d, bearing).\n";
  file << errorModelsYaml(models);
  if (!file) throw Error("cannot write " + path);
}

}  // namespace cuefusion
