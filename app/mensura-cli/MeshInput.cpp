#include "MeshInput.h"

#include <cstdio>

namespace mensura::cli {

void printMeshWarnings(const char* command, const std::string& path, const MeshReadReport& report) {
  for (const std::string& warning : report.warnings)
    std::fprintf(stderr, "mensura-cli %s: warning: %s: %s\n", command, path.c_str(),
                 warning.c_str());
}

} // namespace mensura::cli
