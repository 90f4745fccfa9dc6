// mensura-cli: the command-line face of mensura_core, for batch work and evaluation.

#include "CommandLine.h"
#include "Subcommands.h"
#include "core/common/InputError.h"

#include <cstring>
#include <iostream>

using namespace mensura;

namespace {
void printUsage(std::ostream& out) {
  out << "Usage: mensura-cli <command> [options]   (mensura-cli <command> --help for its options)\n"
         "\nCommands:\n";
  for (const cli::Subcommand& c : cli::subcommands) {
    std::string name = c.name;
    name.resize(18, ' ');
    out << "  " << name << c.summary << "\n";
  }
  out << "\n  --version         print the version\n  --help            show this help\n";
}
} // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    printUsage(std::cerr);
    return 2;
  }
  const std::string command = argv[1];
  if (command == "--help" || command == "-h" || command == "help") {
    printUsage(std::cout);
    return 0;
  }
  if (command == "--version") {
    std::cout << cli::versionLine();
    return 0;
  }
  for (const cli::Subcommand& c : cli::subcommands) {
    if (command != c.name) continue;
    try {
      return c.run(argc - 2, argv + 2);
    } catch (const cli::UsageError& e) {
      std::cerr << "mensura-cli " << command << ": " << e.what() << "\n";
      return 2;
    } catch (const InputError& e) {
      std::cerr << "mensura-cli " << command << ": " << e.what() << "\n";
      return 1;
    } catch (const std::exception& e) {
      std::cerr << "mensura-cli " << command << ": error: " << e.what() << "\n";
      return 1;
    }
  }
  std::cerr << "mensura-cli: unknown command '" << command << "'\n";
  printUsage(std::cerr);
  return 2;
}
