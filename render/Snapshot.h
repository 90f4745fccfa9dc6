#pragma once
// Offscreen pictures of a BodyScene, for the CLI's `render` and the evaluation's picture strips.
// Debian's VTK has no EGL or OSMesa back end, so an X display is needed (Xvfb will do:
// xvfb-run -a -s "-screen 0 1280x800x24").

#include "render/BodyScene.h"
#include "render/ColourMaps.h"

#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mensura::render {

// 8-bit RGB, row 0 at the top.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<unsigned char> rgb;

  Rgb pixel(int x, int y) const {
    const auto i = 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                        static_cast<std::size_t>(x));
    return {rgb[i], rgb[i + 1], rgb[i + 2]};
  }
};

// Why no offscreen picture can be made in this process, or nullopt when one can: DISPLAY is
// not set, or its X server cannot be reached. Asked once, then remembered. renderImage asks
// first, since VTK aborts the whole process when it finds no display.
std::optional<std::string> offscreenRenderingProblem();

// One offscreen window (one X connection and OpenGL context) that renders any number of
// pictures in turn: many tiles share it, since a window each would run the X server out of
// connections (about 75 windows under Xvfb, then VTK aborts the process).
class OffscreenWindow {
public:
  OffscreenWindow(); // throws std::runtime_error when offscreenRenderingProblem() says why
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  // Renders `scene` as it is (camera included) into a width x height picture.
  Image render(BodyScene& scene, int width, int height);

private:
  vtkSmartPointer<vtkRenderWindow> window_;
};

// The same for one picture. Throws std::runtime_error when no OpenGL context can be made.
Image renderImage(BodyScene& scene, int width, int height);
// What `window` last rendered (its back buffer), as an Image. window: in, already rendered.
Image grabImage(vtkRenderWindow& window);

// Lays `tiles` out left to right, `columns` to a row, on `background`; tiles may differ in size
// (each cell is as large as the largest tile).
Image tileImages(const std::vector<Image>& tiles, int columns, Rgb background = {255, 255, 255});

std::string encodePng(const Image& image);
// Writes atomically (a temporary file renamed into place). Throws InputError naming `path`.
void writePng(const Image& image, const std::filesystem::path& path);

} // namespace mensura::render
