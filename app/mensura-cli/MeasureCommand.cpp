// mensura-cli measure: placeholder until the measurement engine lands (issue 2).
#include "Subcommands.h"

#include <iostream>

namespace mensura::cli {
int runMeasure(int, char**) {
  std::cerr << "mensura-cli measure: not implemented yet\n";
  return 1;
}
} // namespace mensura::cli
