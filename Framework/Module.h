#pragma once
// Modules declare what they read and write as typed members:
//   Requires<T>  produced earlier this cycle (an ordering edge in the schedule)
//   Uses<T>      last cycle's value (no edge)
//   Provides<T>  this module's update(T&) produces T
// and derive from Module<Parameters>. See docs/architecture.md.

#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "Framework/ConfigPaths.h"
#include "Framework/Parameters.h"
#include "Framework/RepresentationType.h"

namespace cuefusion {

/// What a module gets at start-up besides its parameters.
struct ModuleContext {
  ConfigPaths paths;
  int robot_id = 0;
};

/// The untyped side of a module, as the scheduler sees it.
class ModuleBase {
 public:
  /// One declared input.
  struct Input {
    const RepresentationType* type;
    bool previous_cycle;   ///< Uses (true) or Requires (false)
    const void** binding;  ///< where the blackboard address goes
  };
  /// One declared output and the update that fills it.
  struct Output {
    const RepresentationType* type;
    std::function<void(void*)> update;
  };

  ModuleBase() = default;
  ModuleBase(const ModuleBase&) = delete;
  ModuleBase& operator=(const ModuleBase&) = delete;
  virtual ~ModuleBase() = default;

  [[nodiscard]] const std::string& name() const { return name_; }
  [[nodiscard]] const std::vector<Input>& inputs() const { return inputs_; }
  [[nodiscard]] const std::vector<Output>& outputs() const { return outputs_; }

  /// Reads the module's parameter file (null node: keep the defaults from code).
  virtual void loadParameters(const YAML::Node& node, const std::string& file) = 0;
  /// The effective parameters as YAML.
  [[nodiscard]] virtual std::string parametersYaml() = 0;
  /// Called once after parameters are loaded (load learned artifacts here).
  virtual void start(const ModuleContext& /*context*/) {}

  void declareInput(const RepresentationType& type, bool previous, const void** binding) {
    inputs_.push_back({&type, previous, binding});
  }
  void declareOutput(const RepresentationType& type, std::function<void(void*)> update) {
    outputs_.push_back({&type, std::move(update)});
  }
  void setName(std::string name) { name_ = std::move(name); }

 private:
  std::string name_;
  std::vector<Input> inputs_;
  std::vector<Output> outputs_;
};

/// A module with a typed parameter struct P (defaults in code, overridden by YAML).
template <class P = NoParameters>
class Module : public ModuleBase {
 public:
  using Parameters = P;
  void loadParameters(const YAML::Node& node, const std::string& file) override {
    ParameterReader::read(node, file, params);
  }
  std::string parametersYaml() override { return ParameterWriter::toYaml(params); }
  /// Sets parameters directly (tests, tools).
  void setParameters(const P& p) { params = p; }
  [[nodiscard]] const P& parameters() const { return params; }

 protected:
  P params{};
};

/// Input produced earlier in this cycle; the scheduler runs its provider first.
template <Representation T>
class Requires {
 public:
  explicit Requires(ModuleBase* owner) {
    owner->declareInput(representationType<T>(), false, reinterpret_cast<const void**>(&value_));
  }
  Requires(const Requires&) = delete;
  Requires& operator=(const Requires&) = delete;
  const T& operator*() const { return *value_; }
  const T* operator->() const { return value_; }
  /// Binds to a value directly (unit tests of one module without a scheduler).
  void bind(const T& value) { value_ = &value; }

 private:
  const T* value_ = nullptr;
};

/// Input as it was at the end of the previous cycle; adds no ordering edge.
template <Representation T>
class Uses {
 public:
  explicit Uses(ModuleBase* owner) {
    owner->declareInput(representationType<T>(), true, reinterpret_cast<const void**>(&value_));
  }
  Uses(const Uses&) = delete;
  Uses& operator=(const Uses&) = delete;
  const T& operator*() const { return *value_; }
  const T* operator->() const { return value_; }
  void bind(const T& value) { value_ = &value; }

 private:
  const T* value_ = nullptr;
};

/// Output: calls owner->update(T&) once per cycle.
template <Representation T>
class Provides {
 public:
  template <class M>
  explicit Provides(M* owner) {
    owner->declareOutput(representationType<T>(),
                         [owner](void* value) { owner->update(*static_cast<T*>(value)); });
  }
  Provides(const Provides&) = delete;
  Provides& operator=(const Provides&) = delete;
};

}  // namespace cuefusion
