#include "ui/Viewport.h"

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <QGuiApplication>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QWheelEvent>

#include <algorithm>

namespace mensura::ui {

namespace {
constexpr int clickSlop = 4; // pixels a click may move and still be a click

template <typename Visit> void forEachRenderer(vtkRendererCollection* renderers, Visit visit) {
  vtkCollectionSimpleIterator it;
  renderers->InitTraversal(it);
  while (vtkRenderer* r = renderers->GetNextRenderer(it)) visit(r);
}
} // namespace

Viewport::Viewport(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
  setMinimumSize(200, 200);

  window_->SetReadyForRendering(false);
  window_->SetOwnContext(false);
  window_->SetMultiSamples(0); // Qt's framebuffer is the one shown; VTK's own stays simple
  window_->SetFrameBlitModeToNoBlit();
  scene_.attachTo(*window_);
  // Edges smoothed by FXAA, one pass over the finished frame, instead of 4x MSAA, which Mesa's
  // software renderer (llvmpipe, all this machine kind has) pays for at every fragment; not on
  // draft frames (setDraft).
  scene_.renderer()->UseFXAAOn();
  window_->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &Viewport::onMakeCurrent);
  window_->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &Viewport::onIsCurrent);
  window_->AddObserver(vtkCommand::WindowFrameEvent, this, &Viewport::onFrame);

  vtkNew<vtkInteractorStyleTrackballCamera> style;
  style->SetDefaultRenderer(scene_.renderer());
  interactor_->SetInteractorStyle(style);
  interactor_->SetRenderWindow(window_);
  interactor_->EnableRenderOff(); // VTK asks (RenderEvent), Qt paints
  interactor_->AddObserver(vtkCommand::RenderEvent, this, &Viewport::onInteractorRender);
}

Viewport::~Viewport() {
  // ~QOpenGLWidget emits aboutToBeDestroyed into this already destroyed subclass: disconnect
  // first and release VTK's GL resources while the context still exists.
  disconnect(contextDestroyed_);
  releaseGraphics();
  window_->RemoveAllObservers();
  interactor_->RemoveAllObservers();
}

void Viewport::releaseGraphics() {
  if (!context()) return;
  makeCurrent();
  window_->Finalize();
  window_->SetReadyForRendering(false);
  doneCurrent();
}

void Viewport::onMakeCurrent(vtkObject*, unsigned long, void*) {
  // Through QOpenGLContext, not QOpenGLWidget::makeCurrent, which rebinds Qt's framebuffer
  // behind VTK's cached state and gives black frames.
  QOpenGLContext* c = context();
  if (c && QOpenGLContext::currentContext() != c) c->makeCurrent(c->surface());
}

void Viewport::onIsCurrent(vtkObject*, unsigned long, void* callData) {
  *static_cast<bool*>(callData) = context() && QOpenGLContext::currentContext() == context();
}

void Viewport::onFrame(vtkObject*, unsigned long, void*) {
  if (!inPaint_) update();
}

void Viewport::onInteractorRender(vtkObject*, unsigned long, void*) {
  update();
}

void Viewport::initializeGL() {
  window_->SetReadyForRendering(true);
  window_->InitializeFromCurrentContext();
  window_->SetForceMaximumHardwareLineWidth(1);
  contextDestroyed_ =
      connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] { releaseGraphics(); });
  interactor_->Initialize();
}

void Viewport::resizeGL(int w, int h) {
  const int pw = static_cast<int>(w * devicePixelRatioF()),
            ph = static_cast<int>(h * devicePixelRatioF());
  window_->SetSize(pw, ph);
  interactor_->SetSize(pw, ph);
  interactor_->ConfigureEvent();
  if (viewPending_ || cameraIsPreset_) {
    viewPending_ = false;
    scene_.setView(pendingView_, aspect());
  }
}

double Viewport::aspect() const {
  return height() > 0 ? double(width()) / height() : 1.0;
}

void Viewport::setView(render::View view) {
  pendingView_ = view;
  cameraIsPreset_ = true;
  if (width() <= 0 || height() <= 0 || !isVisible()) viewPending_ = true;
  scene_.setView(view, aspect());
  update();
}

void Viewport::reframe() {
  if (!cameraIsPreset_) return;
  if (width() <= 0 || height() <= 0 || !isVisible()) viewPending_ = true;
  scene_.setView(pendingView_, aspect());
  update();
}

void Viewport::setAutoFrame(bool on) {
  autoFrame_ = on;
  if (on) keepFramed();
}

void Viewport::keepFramed() {
  if (!autoFrame_) return;
  const double share = framingShare();
  if (share > 1.0 || (share > 0.0 && share < 0.5)) frameBody();
}

void Viewport::frameBody() {
  if (width() <= 0 || height() <= 0 || !isVisible()) {
    viewPending_ = true;
    return;
  }
  if (cameraIsPreset_)
    scene_.setView(pendingView_, aspect());
  else
    scene_.frame(aspect());
  update();
}

void Viewport::setDraft(bool draft) {
  if (draft == draft_) return;
  draft_ = draft;
  update();
}

QImage Viewport::finishedFrame() {
  return whileFinished([this] { return grabFramebuffer(); });
}

void Viewport::paintGL() {
  if (!window_->GetReadyForRendering()) return;
  const bool dragging = dragged_ && QGuiApplication::mouseButtons() != Qt::NoButton;
  const bool draftFrame = !finishing_ && (draft_ || dragging);
  scene_.renderer()->SetUseFXAA(!draftFrame);
  // A draft is drawn at 2/5 of the size, in the lower-left corner of VTK's framebuffer, and
  // scaled up by the blit: a sixth of the fragments (Mesa's rasteriser threads share the cores
  // with the prediction). The viewports are restored at once, so that between frames the
  // camera, picking and the interactor see the whole view.
  const int* size = window_->GetSize();
  const int w = size[0], h = size[1];
  const int dw = draftFrame ? std::max(1, 2 * w / 5) : w;
  const int dh = draftFrame ? std::max(1, 2 * h / 5) : h;
  vtkRendererCollection* renderers = window_->GetRenderers();
  if (draftFrame) forEachRenderer(renderers, [&](vtkRenderer* r) {
      r->SetViewport(0.0, 0.0, double(dw) / w, double(dh) / h);
    });
  inPaint_ = true;
  window_->Render();
  inPaint_ = false;
  if (draftFrame) forEachRenderer(renderers, [](vtkRenderer* r) { r->SetViewport(0, 0, 1, 1); });

  // VTK drew into its own framebuffer: copy it into Qt's.
  QOpenGLExtraFunctions* f = context()->extraFunctions();
  window_->GetState()->ResetFramebufferBindings();
  f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
  // VTK's viewport of a draft may end a pixel short of dw x dh: the last row and column would
  // show the frame before, so they are left out of the copy.
  const int sw = draftFrame ? dw - 1 : w, sh = draftFrame ? dh - 1 : h;
  window_->BlitDisplayFramebuffer(0, 0, 0, sw, sh, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
  // Qt composes with alpha: make the frame opaque.
  f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
  f->glClearColor(0, 0, 0, 1);
  f->glClear(GL_COLOR_BUFFER_BIT);
  f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  ++framesDrawn_;
  emit frameDrawn();
}

void Viewport::forwardMouse(QMouseEvent* event, unsigned long vtkEvent) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  const bool ctrl = event->modifiers() & Qt::ControlModifier;
  const bool shift = event->modifiers() & Qt::ShiftModifier;
  interactor_->SetEventInformationFlipY(
      static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr), ctrl, shift, 0,
      vtkEvent == vtkCommand::LeftButtonPressEvent && event->type() == QEvent::MouseButtonDblClick
          ? 1
          : 0);
  interactor_->SetAltKey(event->modifiers() & Qt::AltModifier ? 1 : 0);
  interactor_->InvokeEvent(vtkEvent, nullptr);
}

void Viewport::mousePressEvent(QMouseEvent* event) {
  pressPosition_ = event->position().toPoint();
  dragged_ = false;
  switch (event->button()) {
  case Qt::LeftButton:
    forwardMouse(event, vtkCommand::LeftButtonPressEvent);
    break;
  case Qt::MiddleButton:
    forwardMouse(event, vtkCommand::MiddleButtonPressEvent);
    break;
  case Qt::RightButton:
    forwardMouse(event, vtkCommand::RightButtonPressEvent);
    break;
  default:
    break;
  }
}

void Viewport::mouseMoveEvent(QMouseEvent* event) {
  if ((event->position().toPoint() - pressPosition_).manhattanLength() > clickSlop) {
    dragged_ = true;
    if (event->buttons() != Qt::NoButton) cameraIsPreset_ = false;
  }
  forwardMouse(event, vtkCommand::MouseMoveEvent);
}

void Viewport::mouseReleaseEvent(QMouseEvent* event) {
  if (dragged_) update(); // the finished frame after a drag's draft frames
  switch (event->button()) {
  case Qt::LeftButton: {
    forwardMouse(event, vtkCommand::LeftButtonReleaseEvent);
    if (!dragged_) {
      const double dpr = devicePixelRatioF();
      const QPointF p = event->position();
      if (const auto m = scene_.pickMeasurement(p.x() * dpr, (height() - p.y()) * dpr, 10.0 * dpr))
        emit measurementPicked(*m);
    }
    break;
  }
  case Qt::MiddleButton:
    forwardMouse(event, vtkCommand::MiddleButtonReleaseEvent);
    break;
  case Qt::RightButton:
    forwardMouse(event, vtkCommand::RightButtonReleaseEvent);
    break;
  default:
    break;
  }
}

void Viewport::mouseDoubleClickEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) forwardMouse(event, vtkCommand::LeftButtonPressEvent);
}

void Viewport::wheelEvent(QWheelEvent* event) {
  const double dpr = devicePixelRatioF();
  const QPointF p = event->position();
  interactor_->SetEventInformationFlipY(
      static_cast<int>(p.x() * dpr), static_cast<int>(p.y() * dpr),
      event->modifiers() & Qt::ControlModifier, event->modifiers() & Qt::ShiftModifier);
  const int delta = event->angleDelta().y();
  cameraIsPreset_ = false;
  if (delta > 0) interactor_->InvokeEvent(vtkCommand::MouseWheelForwardEvent, nullptr);
  if (delta < 0) interactor_->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, nullptr);
  event->accept();
}

void Viewport::keyPressEvent(QKeyEvent* event) {
  // Our own keys only: VTK's default keys (w, s, 3, e, q...) would switch to wireframe,
  // stereo or try to quit.
  switch (event->key()) {
  case Qt::Key_1:
  case Qt::Key_F:
    setView(render::View::Front);
    break;
  case Qt::Key_2:
  case Qt::Key_S:
    setView(render::View::Side);
    break;
  case Qt::Key_3:
  case Qt::Key_B:
    setView(render::View::Back);
    break;
  case Qt::Key_4:
  case Qt::Key_T:
    setView(render::View::Top);
    break;
  case Qt::Key_R:
  case Qt::Key_0:
    resetView();
    break;
  default:
    QOpenGLWidget::keyPressEvent(event);
  }
}

} // namespace mensura::ui
