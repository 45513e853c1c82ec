#include "Framework/Parameters.h"

#include <array>
#include <charconv>
#include <filesystem>

namespace cuefusion {

void ParameterReader::rejectUnknownKeys() const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.as<std::string>();
    if (known_.contains(key)) continue;
    std::string valid;
    for (const auto& k : known_) valid += (valid.empty() ? "" : ", ") + k;
    throw ConfigError(file_, entry.first.Mark().line + 1, prefix_ + key,
                      "unknown key (valid keys: " + (valid.empty() ? "none" : valid) + ")");
  }
}

std::string ParameterWriter::shortest(double value) {
  std::array<char, 32> buffer{};
  auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  std::string text(buffer.data(), ec == std::errc() ? end : buffer.data());
  // Keep a decimal point so the value reads back as a number, not an integer.
  if (text.find_first_of(".eEn") == std::string::npos) text += ".0";
  return text;
}

YAML::Node loadYamlFile(const std::string& path) {
  if (!std::filesystem::exists(path)) throw ConfigError(path, 0, "", "file not found");
  try {
    return YAML::LoadFile(path);
  } catch (const YAML::ParserException& e) {
    throw ConfigError(path, e.mark.line + 1, "", "malformed YAML: " + e.msg);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path, 0, "", std::string("cannot read: ") + e.what());
  }
}

}  // namespace cuefusion
