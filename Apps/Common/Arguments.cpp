#include "Apps/Common/Arguments.h"

#include <charconv>
#include <iostream>
#include <sstream>

#include "Framework/ConfigPaths.h"

namespace cuefusion::app {

Arguments::Arguments(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

Arguments& Arguments::option(const std::string& name, const std::string& value_name,
                             const std::string& help, std::optional<std::string> default_value) {
  specs_.push_back({name, value_name, help, std::move(default_value), false, false, false});
  return *this;
}

Arguments& Arguments::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, std::nullopt, true, false, false});
  return *this;
}

Arguments& Arguments::positional(const std::string& name, const std::string& help, bool required) {
  specs_.push_back({name, name, help, std::nullopt, false, true, required});
  return *this;
}

Arguments& Arguments::standard(bool json) {
  option("config", "DIR", "configuration root", defaultConfigRoot().string());
  if (json) flag("json", "print one JSON document on stdout");
  return *this;
}

const Arguments::Spec* Arguments::findSpec(const std::string& name) const {
  for (const auto& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool Arguments::parse(const std::vector<std::string>& args) {
  std::size_t next_positional = 0;
  std::vector<const Spec*> positionals;
  for (const auto& s : specs_)
    if (s.is_positional) positionals.push_back(&s);
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::cout << usage();
      return false;
    }
    if (a.rfind("--", 0) == 0) {
      std::string name = a.substr(2);
      std::optional<std::string> inline_value;
      if (auto eq = name.find('='); eq != std::string::npos) {
        inline_value = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      const Spec* spec = findSpec(name);
      if (spec == nullptr || spec->is_positional)
        throw UsageError(command_ + ": unknown option '--" + name + "' (see --help)");
      if (spec->is_flag) {
        if (inline_value) throw UsageError(command_ + ": --" + name + " takes no value");
        values_[name] = "1";
      } else if (inline_value) {
        values_[name] = *inline_value;
      } else {
        if (i + 1 >= args.size())
          throw UsageError(command_ + ": --" + name + " needs a value " + spec->value_name);
        values_[name] = args[++i];
      }
    } else {
      if (next_positional >= positionals.size())
        throw UsageError(command_ + ": unexpected argument '" + a + "' (see --help)");
      values_[positionals[next_positional++]->name] = a;
    }
  }
  for (const auto* p : positionals)
    if (p->required && !values_.contains(p->name))
      throw UsageError(command_ + ": missing argument " + p->name + " (see --help)");
  return true;
}

bool Arguments::has(const std::string& name) const {
  if (values_.contains(name)) return true;
  const Spec* s = findSpec(name);
  return s != nullptr && s->default_value.has_value();
}

std::string Arguments::get(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  const Spec* s = findSpec(name);
  if (s != nullptr && s->default_value) return *s->default_value;
  throw UsageError(command_ + ": --" + name + " is required");
}

int Arguments::getInt(const std::string& name) const {
  const std::string v = get(name);
  int result = 0;
  auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), result);
  if (ec != std::errc() || end != v.data() + v.size())
    throw UsageError(command_ + ": --" + name + " expects an integer, got '" + v + "'");
  return result;
}

std::vector<std::string> Arguments::getList(const std::string& name) const {
  std::vector<std::string> items;
  std::istringstream list(get(name));
  std::string item;
  while (std::getline(list, item, ',')) items.push_back(item);
  return items;
}

double Arguments::getDouble(const std::string& name) const {
  const std::string v = get(name);
  try {
    std::size_t used = 0;
    const double result = std::stod(v, &used);
    if (used == v.size()) return result;
  } catch (const std::exception&) {
  }
  throw UsageError(command_ + ": --" + name + " expects a number, got '" + v + "'");
}

std::string Arguments::usage() const {
  std::string text = "usage: cuefusion " + command_;
  for (const auto& s : specs_) {
    if (s.is_positional) text += s.required ? " " + s.name : " [" + s.name + "]";
  }
  text += " [options]\n\n" + summary_ + "\n\noptions:\n";
  for (const auto& s : specs_) {
    std::string left = s.is_positional ? "  " + s.name : "  --" + s.name;
    if (!s.is_flag && !s.is_positional) left += " " + s.value_name;
    if (left.size() < 26) left.resize(26, ' ');
    text += left + " " + s.help;
    if (s.default_value) text += " (default: " + *s.default_value + ")";
    text += "\n";
  }
  text += "  --help                   show this help\n";
  return text;
}

}  // namespace cuefusion::app
