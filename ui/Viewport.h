#pragma once
// The 3D view of the designer: a Qt6 QOpenGLWidget hosting VTK's vtkGenericOpenGLRenderWindow
// (Debian's VTK Qt widget is built for Qt5, see docs/qt6-vtk-on-debian.md), showing a
// render::BodyScene. Trackball rotate (left drag), pan (middle or shift+left), zoom (right drag,
// wheel); a click near a drawn measurement picks it. VTK draws only inside paintGL.

#include "render/BodyScene.h"

#include <vtkNew.h>

#include <QImage>
#include <QOpenGLWidget>
#include <QPoint>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace mensura::ui {

class Viewport : public QOpenGLWidget {
  Q_OBJECT
public:
  explicit Viewport(QWidget* parent = nullptr);
  ~Viewport() override;

  render::BodyScene& scene() { return scene_; }

  // Aims the camera (at the current widget size) and repaints.
  void setView(render::View view);
  void resetView() { setView(render::View::Front); }
  // Re-aims the current standard view when the user has not moved the camera since, so that
  // what joined the scene (height rods, the scalar bar) is framed too; else leaves it alone.
  void reframe();
  // Auto-frame (on by default): keepFramed() re-aims the camera when the body (with its height
  // rods) no longer fits the view or has shrunk to less than half of it, keeping the camera's
  // direction. frameBody() does so at once, whatever the setting.
  void setAutoFrame(bool on);
  bool autoFrame() const { return autoFrame_; }
  void keepFramed();
  void frameBody();
  // How much of the view the body spans (BodyScene::framingShare at this widget's aspect).
  double framingShare() const { return scene_.framingShare(aspect()); }
  // Call after changing the scene; schedules a repaint.
  void refresh() { update(); }
  // Draft frames, for a body on its way to its final shape and while a mouse button drags the
  // camera, are drawn at 2/5 of the size and scaled up, without the FXAA pass: on Mesa's
  // software renderer a finished frame took 34 ms at 448 x 824, without FXAA 21, and the
  // rasteriser threads share the cores with the prediction, so a draft has a sixth of the
  // fragments to fill. The next frame after setDraft(false) or the release is finished again.
  void setDraft(bool draft);
  bool draft() const { return draft_; }
  // The view as a finished frame, whatever is on screen: for screenshots.
  QImage finishedFrame();
  // The frames drawn while `grab` runs (QWidget::grab of the window, say) are finished ones.
  template <typename Grab> auto whileFinished(Grab grab) {
    finishing_ = true;
    struct Restore {
      Viewport& v;
      ~Restore() {
        v.finishing_ = false;
        if (v.draft_) v.update();
      }
    } restore{*this};
    return grab();
  }
  // Frames drawn so far (paintGL calls), for tests and latency measurement.
  long framesDrawn() const { return framesDrawn_; }

  QSize sizeHint() const override { return {640, 800}; }

signals:
  // A click (press and release without dragging) within a few pixels of a drawn measurement.
  void measurementPicked(int measurement);
  // Emitted at the end of every paintGL, after the frame is in Qt's framebuffer.
  void frameDrawn();

protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;

private:
  void onMakeCurrent(vtkObject*, unsigned long, void*);
  void onIsCurrent(vtkObject*, unsigned long, void* callData);
  void onFrame(vtkObject*, unsigned long, void*);
  void onInteractorRender(vtkObject*, unsigned long, void*);
  void releaseGraphics();
  void forwardMouse(QMouseEvent* event, unsigned long vtkEvent);
  double aspect() const;

  render::BodyScene scene_;
  vtkNew<vtkGenericOpenGLRenderWindow> window_;
  vtkNew<vtkGenericRenderWindowInteractor> interactor_;
  QMetaObject::Connection contextDestroyed_;
  bool inPaint_ = false;
  bool viewPending_ = true; // aim the camera once the first size is known
  render::View pendingView_ = render::View::Front;
  // The camera is a standard view the user has not moved since: it is re-aimed when the
  // widget is resized, so the body stays framed.
  bool cameraIsPreset_ = true;
  bool autoFrame_ = true;
  QPoint pressPosition_;
  bool dragged_ = false;
  bool draft_ = false;
  bool finishing_ = false; // finishedFrame() is drawing
  long framesDrawn_ = 0;
};

} // namespace mensura::ui
