#pragma once
// What the mesh readers found suspicious in a mesh a subcommand read (non-manifold edges, faces
// that disagree on orientation, unused vertices), printed as warnings on stderr, one line each:
// "mensura-cli measure: warning: m.obj: 1 non-manifold edge(s), ...". Subcommands print them
// once the mesh passed their own checks, so that a refused input gives one line: its error.

#include "core/io/MeshContents.h"

#include <string>

namespace mensura::cli {

// command: in, the subcommand's name; path: in, the mesh file; report: in, what readMesh said.
void printMeshWarnings(const char* command, const std::string& path, const MeshReadReport& report);

} // namespace mensura::cli
