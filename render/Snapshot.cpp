#include "render/Snapshot.h"

#include "core/io/AtomicFile.h"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

#include <X11/Xlib.h>

namespace mensura::render {

Image grabImage(vtkRenderWindow& window) {
  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(&window);
  grab->SetInputBufferTypeToRGB();
  grab->ReadFrontBufferOff();
  grab->Update();
  vtkImageData* data = grab->GetOutput();
  int dims[3];
  data->GetDimensions(dims);

  Image image;
  image.width = dims[0];
  image.height = dims[1];
  image.rgb.resize(3 * static_cast<std::size_t>(dims[0]) * static_cast<std::size_t>(dims[1]));
  const auto* source = static_cast<const unsigned char*>(data->GetScalarPointer());
  const auto row = 3 * static_cast<std::size_t>(dims[0]);
  for (int y = 0; y < dims[1]; ++y) // VTK's rows start at the bottom
    std::memcpy(image.rgb.data() + row * static_cast<std::size_t>(y),
                source + row * static_cast<std::size_t>(dims[1] - 1 - y), row);
  return image;
}

std::optional<std::string> offscreenRenderingProblem() {
  static const std::optional<std::string> problem = []() -> std::optional<std::string> {
    const char* name = std::getenv("DISPLAY");
    if (!name || !*name)
      return std::string("no X display: DISPLAY is not set, and VTK needs one to render "
                         "(run under xvfb-run -a, or set DISPLAY)");
    Display* display = XOpenDisplay(nullptr);
    if (!display)
      return "cannot connect to the X display \"" + std::string(name) +
             "\" (is its X server running? xvfb-run -a provides one)";
    // Kept open for the process's life, not closed: an X server resets when its last client
    // leaves, and a fresh Xvfb (xvfb-run) whose only client was this check then refused VTK's
    // own connection a moment later ("bad X server connection"), in about half the runs of
    // BodySceneTest on a busy machine. It is closed at exit.
    static Display* keptOpen = nullptr;
    keptOpen = display;
    std::atexit([] { XCloseDisplay(keptOpen); });
    return std::nullopt;
  }();
  return problem;
}

OffscreenWindow::OffscreenWindow() {
  if (const auto problem = offscreenRenderingProblem()) throw std::runtime_error(*problem);
  window_ = vtkSmartPointer<vtkRenderWindow>::New();
  window_->SetOffScreenRendering(1);
  window_->SetMultiSamples(8);
}

Image OffscreenWindow::render(BodyScene& scene, int width, int height) {
  if (width <= 0 || height <= 0) throw std::invalid_argument("the picture size must be positive");
  window_->SetSize(width, height);
  scene.attachTo(*window_);
  window_->Render();
  Image image = grabImage(*window_);
  scene.detachFrom(*window_);
  return image;
}

Image renderImage(BodyScene& scene, int width, int height) {
  OffscreenWindow window;
  return window.render(scene, width, height);
}

Image tileImages(const std::vector<Image>& tiles, int columns, Rgb background) {
  if (tiles.empty()) return {};
  columns = std::clamp(columns, 1, static_cast<int>(tiles.size()));
  int cellWidth = 0, cellHeight = 0;
  for (const Image& t : tiles) {
    cellWidth = std::max(cellWidth, t.width);
    cellHeight = std::max(cellHeight, t.height);
  }
  const int rows = (static_cast<int>(tiles.size()) + columns - 1) / columns;
  Image out;
  out.width = cellWidth * columns;
  out.height = cellHeight * rows;
  out.rgb.resize(3 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  for (std::size_t i = 0; i < out.rgb.size(); i += 3)
    std::copy(background.begin(), background.end(), out.rgb.begin() + static_cast<long>(i));
  for (std::size_t k = 0; k < tiles.size(); ++k) {
    const Image& t = tiles[k];
    const int x0 = static_cast<int>(k) % columns * cellWidth + (cellWidth - t.width) / 2;
    const int y0 = static_cast<int>(k) / columns * cellHeight + (cellHeight - t.height) / 2;
    for (int y = 0; y < t.height; ++y)
      std::memcpy(out.rgb.data() + 3 * (static_cast<std::size_t>(y0 + y) * out.width + x0),
                  t.rgb.data() + 3 * static_cast<std::size_t>(y) * t.width,
                  3 * static_cast<std::size_t>(t.width));
  }
  return out;
}

std::string encodePng(const Image& image) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* target = static_cast<unsigned char*>(data->GetScalarPointer());
  const auto row = 3 * static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y)
    std::memcpy(target + row * static_cast<std::size_t>(image.height - 1 - y),
                image.rgb.data() + row * static_cast<std::size_t>(y), row);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(data);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  return {reinterpret_cast<const char*>(bytes->GetPointer(0)),
          static_cast<std::size_t>(bytes->GetNumberOfValues())};
}

void writePng(const Image& image, const std::filesystem::path& path) {
  writeFileAtomically(path, encodePng(image));
}

} // namespace mensura::render
