#pragma once
#include <stdexcept>
#include <string>

namespace cuefusion {

/// Base of every error cuefusion reports to a person (config, schedule, bad arguments).
class Error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A configuration problem, located by file, line (1-based, 0 if unknown) and key.
class ConfigError : public Error {
 public:
  ConfigError(std::string file, int line, std::string key, const std::string& what)
      : Error(format(file, line, key, what)),
        file_(std::move(file)),
        line_(line),
        key_(std::move(key)) {}
  [[nodiscard]] const std::string& file() const { return file_; }
  [[nodiscard]] int line() const { return line_; }
  [[nodiscard]] const std::string& key() const { return key_; }

 private:
  static std::string format(const std::string& file, int line, const std::string& key,
                            const std::string& what) {
    std::string text = file;
    if (line > 0) text += ":" + std::to_string(line);
    text += ": ";
    if (!key.empty()) text += "key '" + key + "': ";
    return text + what;
  }
  std::string file_;
  int line_;
  std::string key_;
};

/// The provider graph cannot be built (cycle, missing or duplicate provider, unknown name).
class ScheduleError : public Error {
 public:
  using Error::Error;
};

}  // namespace cuefusion
