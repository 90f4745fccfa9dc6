#include "render/BodyScene.h"

#include <vtkVersion.h>

namespace mensura::render {
int vtkMajorVersion() { return vtkVersion::GetVTKMajorVersion(); }
} // namespace mensura::render
