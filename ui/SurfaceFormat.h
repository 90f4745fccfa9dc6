#pragma once
// The OpenGL format VTK needs (3.2 core, depth 24, alpha 8), without multisampling: the
// viewport smooths edges with FXAA. Must run before QApplication is made: in main(), and in
// Qt Test's initMain().

namespace mensura::ui {
void setDefaultSurfaceFormat();
}
