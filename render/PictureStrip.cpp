#include "render/PictureStrip.h"

#include "render/BodyScene.h"

#include <vtkNew.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <stdexcept>

namespace mensura::render {

Image renderPictureStrip(const std::vector<StripRow>& rows, const Faces& faces,
                         const Eigen::Vector3d& up, const Eigen::Vector3d& front, int tileWidth,
                         int tileHeight, View view) {
  if (rows.empty()) return {};
  const std::size_t columns = rows.front().bodies.size();
  Eigen::AlignedBox3d frame;
  for (const StripRow& row : rows) {
    if (row.bodies.size() != columns || (!row.captions.empty() && row.captions.size() != columns))
      throw std::invalid_argument("renderPictureStrip: every row needs one body per column");
    for (const Vertices& v : row.bodies)
      for (Eigen::Index i = 0; i < v.rows(); ++i)
        frame.extend(v.row(i).transpose());
  }
  OffscreenWindow window;
  std::vector<Image> tiles;
  for (const StripRow& row : rows)
    for (std::size_t c = 0; c < columns; ++c) {
      BodyScene scene;
      scene.setAxes(up, front);
      scene.setMesh(row.bodies[c], faces);
      scene.setBackground({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0});
      scene.setView(view, double(tileWidth) / tileHeight, frame);
      vtkNew<vtkTextActor> text;
      const std::string caption =
          row.label + (row.captions.empty() ? std::string() : "\n" + row.captions[c]);
      text->SetInput(caption.c_str());
      text->GetTextProperty()->SetFontSize(14);
      text->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
      text->SetDisplayPosition(6, tileHeight - 40);
      scene.renderer()->AddActor2D(text);
      tiles.push_back(window.render(scene, tileWidth, tileHeight));
      scene.renderer()->RemoveActor2D(text);
    }
  return tileImages(tiles, int(columns));
}

} // namespace mensura::render
