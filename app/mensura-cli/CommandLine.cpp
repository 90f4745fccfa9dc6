#include "CommandLine.h"

#include <charconv>
#include <cmath>
#include <iostream>
#include <sstream>

namespace mensura::cli {

std::string versionLine() { return "mensura-cli " MENSURA_VERSION "\n"; }

CommandLine::CommandLine(std::string command, std::string summary)
    : command_(std::move(command)), summary_(std::move(summary)) {}

CommandLine& CommandLine::option(const std::string& name, const std::string& valueName,
                                 const std::string& help,
                                 std::optional<std::string> defaultValue) {
  specs_.push_back({name, valueName, help, std::move(defaultValue), false});
  return *this;
}

CommandLine& CommandLine::flag(const std::string& name, const std::string& help) {
  specs_.push_back({name, "", help, std::nullopt, true});
  return *this;
}

CommandLine& CommandLine::alias(const std::string& other, const std::string& name) {
  aliases_[other] = name;
  return *this;
}

const CommandLine::Spec* CommandLine::find(const std::string& name) const {
  for (const Spec& s : specs_)
    if (s.name == name) return &s;
  return nullptr;
}

bool CommandLine::parse(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << help();
      return false;
    }
    if (arg == "--version") {
      std::cout << versionLine();
      return false;
    }
    if (arg.rfind("--", 0) != 0)
      throw UsageError("unexpected argument '" + arg + "' (see " + command_ + " --help)");
    std::string name = arg.substr(2);
    std::optional<std::string> inlineValue;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    if (const auto a = aliases_.find(name); a != aliases_.end()) name = a->second;
    const Spec* spec = find(name);
    if (!spec) throw UsageError("unknown option --" + name + " (see " + command_ + " --help)");
    if (spec->isFlag) {
      if (inlineValue) throw UsageError("--" + name + " takes no value");
      values_[name] = std::string("1"); // not = "1": GCC 12 warns falsely (-Wrestrict)
      continue;
    }
    if (inlineValue) {
      values_[name] = *inlineValue;
    } else {
      if (i + 1 >= argc) throw UsageError("--" + name + " needs a value: " + spec->valueName);
      values_[name] = argv[++i];
    }
  }
  return true;
}

bool CommandLine::given(const std::string& name) const { return values_.count(name) > 0; }

bool CommandLine::has(const std::string& name) const {
  const Spec* spec = find(name);
  return given(name) || (spec && spec->defaultValue);
}

std::string CommandLine::text(const std::string& name) const {
  if (const auto it = values_.find(name); it != values_.end()) return it->second;
  const Spec* spec = find(name);
  if (spec && spec->defaultValue) return *spec->defaultValue;
  throw UsageError("--" + name + " is required (see " + command_ + " --help)");
}

std::string CommandLine::required(const std::string& name) const { return text(name); }

double CommandLine::number(const std::string& name) const {
  const std::string value = text(name);
  double result = 0.0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc{} || end != value.data() + value.size() || !std::isfinite(result))
    throw UsageError("--" + name + " needs a number, not '" + value + "'");
  return result;
}

int CommandLine::integer(const std::string& name) const {
  const std::string value = text(name);
  int result = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc{} || end != value.data() + value.size())
    throw UsageError("--" + name + " needs an integer, not '" + value + "'");
  return result;
}

int CommandLine::integer(const std::string& name, int min, int max) const {
  const std::string value = text(name);
  long long result = 0;
  const auto [end, error] = std::from_chars(value.data(), value.data() + value.size(), result);
  if (error != std::errc{} || end != value.data() + value.size() || result < min || result > max)
    throw UsageError("--" + name + " must be a whole number from " + std::to_string(min) + " to " +
                     std::to_string(max) + ", not '" + value + "'");
  return static_cast<int>(result);
}

std::string CommandLine::help() const {
  std::ostringstream out;
  out << "Usage: " << command_ << " [options]\n" << summary_ << "\n\nOptions:\n";
  for (const Spec& s : specs_) {
    std::string left = "  --" + s.name + (s.isFlag ? "" : " " + s.valueName);
    if (left.size() < 30) left.resize(30, ' ');
    else left += "  ";
    out << left << s.help;
    if (s.defaultValue) out << " (default: " << *s.defaultValue << ")";
    out << "\n";
  }
  out << "  --version                   print the version\n"
         "  --help                      show this help\n";
  return out.str();
}

} // namespace mensura::cli
