#pragma once
// The options every mesh export of mensura-cli takes (predict, convert): the unit, the up axis
// and whether to write vertex normals, spelt and checked in one place.

#include "CommandLine.h"

#include "core/io/MeshExport.h"

namespace mensura::cli {

// Adds --units, --up and --no-normals to `cl`.
void addExportFlags(CommandLine& cl);

// The options given (colours are left unset). Throws UsageError for a unit or axis it does not
// know.
ExportOptions exportOptions(const CommandLine& cl);

// The extensions Mensura writes, for messages: ".obj, .ply, .stl or .glb".
inline constexpr const char* writableMeshExtensions = ".obj, .ply, .stl or .glb";

// An axis option's value: x, y, z, -x, -y or -z. Throws UsageError naming --option otherwise.
Eigen::Vector3d signedAxisOption(const std::string& text, const std::string& option);

// True if `path` ends in one of them.
bool isWritableMesh(const std::filesystem::path& path);

} // namespace mensura::cli
