#pragma once
// The body as a VTK scene, without any window: a smooth-shaded mesh, an optional colour map with
// its scalar bar (labelled in the current unit), measurement overlays coloured by error, the
// highlight of one measurement and the standard camera views. The GUI's viewport and the
// offscreen snapshots (Snapshot.h) attach the same scene to their render window.
//
// Overlays are drawn twice: depth-tested on the body, and faintly on top of it (a second
// renderer layer) so that the hidden half of a circumference or a breadth through the body is
// still readable.

#include "core/mesh/TriangleMesh.h"
#include "render/CameraViews.h"
#include "render/ColourMaps.h"
#include "render/MeasurementOverlay.h"
#include "core/common/LengthUnit.h"

#include <vtkSmartPointer.h>

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

class vtkActor;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkRenderWindow;
class vtkRenderer;
class vtkScalarBarActor;
class vtkTextActor;

namespace mensura::render {

class BodyScene {
public:
  BodyScene();
  ~BodyScene();
  BodyScene(const BodyScene&) = delete;
  BodyScene& operator=(const BodyScene&) = delete;

  // Adds the scene's renderers (body layer and overlay layer) to `window`. A scene belongs to
  // one window at a time.
  void attachTo(vtkRenderWindow& window);
  void detachFrom(vtkRenderWindow& window);
  vtkRenderer* renderer() const; // the body layer (pick and camera here)

  // A new body, possibly of a new topology. Throws std::invalid_argument for a non-finite
  // coordinate or a face index out of range; the scene then keeps what it showed.
  void setMesh(const Vertices& vertices, const Faces& faces);
  // New positions for the current topology (the slider path: no reallocation). Same throws,
  // and for a vertex count that does not match the faces.
  void setVertices(const Vertices& vertices);
  const Vertices& vertices() const { return vertices_; }
  const Faces& faces() const { return faces_; }
  Eigen::AlignedBox3d bounds() const;

  void setAxes(const Eigen::Vector3d& up, const Eigen::Vector3d& front);

  // Per-vertex signed values in mm, shown with the diverging map over [-range, range] (range in
  // mm; <= 0 picks symmetricRange of the values, at least 0.5 mm, rounded up to a round number) and
  // a scalar bar titled `title (unit)`. Non-finite values show grey. Returns the range used, in mm.
  // Throws std::invalid_argument for a size that is not the vertex count.
  double setColourMap(const Eigen::VectorXd& valuesMm, const std::string& title, LengthUnit unit,
                      double rangeMm = 0.0);
  void clearColourMap();
  bool hasColourMap() const { return colourValues_.has_value(); }
  // What the last setColourMap found non-finite (the NaN guard's count).
  int nonFiniteColourValues() const { return nonFinite_; }

  // The colour of each vertex as rendered: the map's colours, or the plain body colour.
  std::vector<Rgb> vertexColours() const;

  void setOverlays(std::vector<MeasurementOverlay> overlays);
  const std::vector<MeasurementOverlay>& overlays() const { return overlays_; } // cleared by setMesh
  void setOverlaysVisible(bool visible);
  bool overlaysVisible() const { return overlaysVisible_; }
  // Draws one measurement bold (shown even when the overlays are hidden); -1 for none.
  void setHighlight(int measurement);
  int highlight() const { return highlight_; }

  // The measurement whose overlay passes nearest the display point (pixels, origin bottom left,
  // as VTK's display coordinates), if one is within `tolerance` pixels. Needs an attached,
  // rendered window (for the viewport size).
  std::optional<int> pickMeasurement(double x, double y, double tolerance = 10.0) const;

  // Aims the camera for a standard view; aspect is the viewport's width / height.
  // frame: in, the box to fit (default: the body's bounds); pictures that compare bodies side by
  //        side pass one common box so that all are drawn at the same scale.
  void setView(View view, double aspect, const std::optional<Eigen::AlignedBox3d>& frame = {});
  // The front view (what "reset view" means).
  void resetView(double aspect) { setView(View::Front, aspect); }

  // The box a view frames: the body and what is drawn beside it (height rods).
  Eigen::AlignedBox3d framingBox() const;
  // How much of the viewport (aspect width/height) the framing box's projection spans at the
  // current camera: the larger of its width and height shares, in the part of the viewport
  // beside the scalar bar; above 1 (or the box behind the camera) it does not fit. 0 when empty.
  double framingShare(double aspect) const;
  // Re-aims the camera along its current direction and up so that the framing box fits, as
  // setView does for a standard view.
  void frame(double aspect);

  void setBackground(const Eigen::Vector3d& bottom, const Eigen::Vector3d& top);

private:
  void checkFinite(const Vertices& vertices) const;
  void updateGeometry();
  void updateOverlays();

  Vertices vertices_;
  Faces faces_;
  Vertices normals_;
  Eigen::Vector3d up_ = Eigen::Vector3d::UnitY();
  Eigen::Vector3d front_ = Eigen::Vector3d::UnitZ();

  std::optional<Eigen::VectorXd> colourValues_; // mm, NaN-guarded
  double colourRange_ = 1.0;                    // mm
  int nonFinite_ = 0;

  std::vector<MeasurementOverlay> overlays_;
  std::vector<OverlayPiece> pieces_;
  bool overlaysVisible_ = true;
  int highlight_ = -1;

  vtkSmartPointer<vtkRenderer> renderer_, overlayRenderer_;
  vtkSmartPointer<vtkPolyData> body_;
  vtkSmartPointer<vtkPolyDataMapper> bodyMapper_;
  vtkSmartPointer<vtkActor> bodyActor_;
  vtkSmartPointer<vtkScalarBarActor> scalarBar_;
  vtkSmartPointer<vtkTextActor> scalarTitle_;
  vtkSmartPointer<vtkActor> overlayActor_, overlayXrayActor_, highlightActor_, highlightXrayActor_;
};

// The colour of a body without a map (a light skin tone).
inline constexpr Rgb bodyColour{222, 196, 178};

} // namespace mensura::render
