#pragma once
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "Framework/Error.h"

namespace cuefusion::app {

/// A bad command line; main prints it as one line and exits with status 2.
class UsageError : public Error {
 public:
  using Error::Error;
};

/// A small declarative command-line parser: options (--name VALUE), flags (--name) and
/// positionals, with --help generated from the declarations.
class Arguments {
 public:
  Arguments(std::string command, std::string summary);

  Arguments& option(const std::string& name, const std::string& value_name, const std::string& help,
                    std::optional<std::string> default_value = {});
  Arguments& flag(const std::string& name, const std::string& help);
  Arguments& positional(const std::string& name, const std::string& help, bool required = true);
  /// --config DIR (default: the repository's Config/) and --json.
  Arguments& standard(bool json = true);

  /// Parses args; returns false when --help was given (usage already printed).
  bool parse(const std::vector<std::string>& args);

  [[nodiscard]] bool has(const std::string& name) const;
  [[nodiscard]] std::string get(const std::string& name) const;
  [[nodiscard]] int getInt(const std::string& name) const;
  /// The comma-separated items of an option's value, empty ones kept ("a,,b" -> a, "", b; a
  /// trailing comma adds none), for the command to validate.
  [[nodiscard]] std::vector<std::string> getList(const std::string& name) const;
  [[nodiscard]] double getDouble(const std::string& name) const;
  [[nodiscard]] std::string usage() const;

 private:
  struct Spec {
    std::string name, value_name, help;
    std::optional<std::string> default_value;
    bool is_flag = false;
    bool is_positional = false;
    bool required = false;
  };
  const Spec* findSpec(const std::string& name) const;
  std::string command_, summary_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
};

}  // namespace cuefusion::app
