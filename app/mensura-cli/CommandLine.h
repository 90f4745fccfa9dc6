#pragma once
// A small option parser shared by every subcommand, so that all of them spell options the same
// way and `--help` lists every option with its default.

#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mensura::cli {

// The most worker threads a --threads option accepts: beyond the cores it only costs memory,
// and far beyond it the OS refuses to start them.
inline constexpr int maxThreads = 256;

// Bad usage: unknown option, missing value, wrong number. Exit code 2.
class UsageError : public std::runtime_error {
public:
  using std::runtime_error::runtime_error;
};

// "mensura-cli <version>": what --version prints, at the top level and after any subcommand.
std::string versionLine();

class CommandLine {
public:
  // command: in, e.g. "mensura-cli measure"; summary: in, one line for --help
  CommandLine(std::string command, std::string summary);

  // --name VALUE. A default is shown in --help and returned when the option is absent.
  CommandLine& option(const std::string& name, const std::string& valueName,
                      const std::string& help, std::optional<std::string> defaultValue = {});
  // --name, no value.
  CommandLine& flag(const std::string& name, const std::string& help);
  // --other is read as --name (another spelling, not listed in --help).
  CommandLine& alias(const std::string& other, const std::string& name);

  // Returns false when --help or --version was given (the help text or the version is then
  // printed to stdout).
  // Throws UsageError for anything it does not understand.
  bool parse(int argc, char** argv);

  bool has(const std::string& name) const;       // given, or has a default
  bool given(const std::string& name) const;     // given on the command line
  std::string text(const std::string& name) const;   // throws UsageError if absent
  std::string required(const std::string& name) const; // same, with a "--x is required" message
  double number(const std::string& name) const;
  int integer(const std::string& name) const;
  // The same, refused outside [min, max] with a message naming the range.
  int integer(const std::string& name, int min, int max) const;
  std::string help() const;

private:
  struct Spec {
    std::string name, valueName, help;
    std::optional<std::string> defaultValue;
    bool isFlag = false;
  };
  const Spec* find(const std::string& name) const;

  std::string command_, summary_;
  std::vector<Spec> specs_;
  std::map<std::string, std::string> values_;
  std::map<std::string, std::string> aliases_;
};

} // namespace mensura::cli
