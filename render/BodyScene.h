#pragma once
// Placeholder: the VTK scene of a body lands with the GUI issue.
namespace mensura::render {
int vtkMajorVersion();
}
