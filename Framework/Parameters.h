#pragma once
// Typed parameter structs: each module's parameters are a struct with defaults in code and a
// visit() member that names its fields, e.g.
//   struct SonarModelParameters {
//     double max_range_m = 1.5;
//     template <class V> void visit(V& v) { v("max_range_m", max_range_m); }
//   };
// The visitors below read them from YAML (with file/line/key errors), write them back out,
// and list their keys.

#include <yaml-cpp/yaml.h>

#include <concepts>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "Framework/Error.h"

namespace cuefusion {

/// Parameters of a module that has none.
struct NoParameters {
  template <class V>
  void visit(V& /*visitor*/) {}
};

/// Reads a parameter struct from a YAML mapping; unknown keys and wrong types are errors.
class ParameterReader {
 public:
  ParameterReader(const YAML::Node& node, std::string file) : node_(node), file_(std::move(file)) {}

  /// Reads every field of params and then rejects keys the struct does not have.
  template <class P>
  static void read(const YAML::Node& node, const std::string& file, P& params) {
    if (!node || node.IsNull()) return;
    if (!node.IsMap())
      throw ConfigError(file, node.Mark().line + 1, "", "expected a mapping of parameter keys");
    ParameterReader reader(node, file);
    params.visit(reader);
    reader.rejectUnknownKeys();
  }

  template <class T>
  void operator()(std::string_view key, T& value) {
    known_.emplace(key);
    const YAML::Node child = node_[std::string(key)];
    if (!child) return;  // keep the default from code
    readValue(child, std::string(key), value);
  }

  void rejectUnknownKeys() const;

 private:
  template <class T>
  void readValue(const YAML::Node& child, const std::string& key, T& value) const {
    if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
      readScalar(child, key, value);
    } else if constexpr (requires {
                           typename T::value_type;
                           value.push_back({});
                         }) {
      if (!child.IsSequence())
        throw ConfigError(file_, child.Mark().line + 1, key, "expected a list");
      value.clear();
      for (std::size_t i = 0; i < child.size(); ++i) {
        typename T::value_type element{};
        readValue(child[i], key + "[" + std::to_string(i) + "]", element);
        value.push_back(element);
      }
    } else {
      if (!child.IsMap())
        throw ConfigError(file_, child.Mark().line + 1, key, "expected a mapping");
      ParameterReader nested(child, file_);
      nested.prefix_ = key + ".";
      value.visit(nested);
      nested.rejectUnknownKeys();
    }
  }

  template <class T>
  void readScalar(const YAML::Node& child, const std::string& key, T& value) const {
    if (!child.IsScalar())
      throw ConfigError(file_, child.Mark().line + 1, prefix_ + key,
                        std::string("expected ") + typeName<T>());
    try {
      value = child.as<T>();
    } catch (const YAML::Exception&) {
      throw ConfigError(
          file_, child.Mark().line + 1, prefix_ + key,
          std::string("expected ") + typeName<T>() + ", got '" + child.Scalar() + "'");
    }
  }

  template <class T>
  static const char* typeName() {
    if constexpr (std::is_same_v<T, bool>)
      return "a boolean (true/false)";
    else if constexpr (std::is_integral_v<T>)
      return "an integer";
    else if constexpr (std::is_floating_point_v<T>)
      return "a number";
    else
      return "a string";
  }

  YAML::Node node_;
  std::string file_;
  std::string prefix_;
  std::set<std::string, std::less<>> known_;
};

/// Writes a parameter struct as YAML (effective parameters in logs and `modules`).
class ParameterWriter {
 public:
  explicit ParameterWriter(YAML::Emitter& out) : out_(out) {}
  template <class P>
  static std::string toYaml(P& params) {
    YAML::Emitter out;
    out << YAML::BeginMap;
    ParameterWriter writer(out);
    params.visit(writer);
    out << YAML::EndMap;
    return out.c_str();
  }
  template <class T>
  void operator()(std::string_view key, T& value) {
    out_ << YAML::Key << std::string(key) << YAML::Value;
    write(value);
  }

 private:
  template <class T>
  void write(T& value) {
    if constexpr (std::is_same_v<T, std::string> || std::is_arithmetic_v<T>) {
      if constexpr (std::is_floating_point_v<T>) {
        out_ << shortest(static_cast<double>(value));
      } else {
        out_ << value;
      }
    } else if constexpr (requires {
                           typename T::value_type;
                           value.push_back({});
                         }) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (auto& element : value) write(element);
      out_ << YAML::EndSeq;
    } else {
      out_ << YAML::BeginMap;
      value.visit(*this);
      out_ << YAML::EndMap;
    }
  }
  /// The shortest text that reads back as the same double.
  static std::string shortest(double value);
  YAML::Emitter& out_;
};

/// Loads a YAML file, turning parse errors into ConfigError with the file and line.
YAML::Node loadYamlFile(const std::string& path);

}  // namespace cuefusion
