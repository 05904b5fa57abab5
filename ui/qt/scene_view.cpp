#include "ui/qt/scene_view.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>
#include <cmath>

#include "core/error.h"
#include "ui/renderer.h"
#include "ui/scene_painter.h"

namespace attache::ui {

namespace {
constexpr double kOrbitDegPerPixel = 0.4;
constexpr double kWheelZoomPerNotch = 0.88;  // distance factor per 15-degree wheel step
constexpr double kWheelNotchDeg = 15.0;
}  // namespace

SceneView::SceneView(QWidget* parent) : QOpenGLWidget(parent) {
  setFocusPolicy(Qt::StrongFocus);
  setMouseTracking(false);
}

SceneView::~SceneView() {
  // ~QOpenGLWidget destroys the context after this destructor has run, and its
  // aboutToBeDestroyed signal would call releaseGl on a SceneView that no longer exists (UBSan:
  // "downcast of address ... which does not point to an object of type 'SceneView'").
  if (QOpenGLContext* ctx = context())
    disconnect(ctx, &QOpenGLContext::aboutToBeDestroyed, this, &SceneView::releaseGl);
  // GL objects must be deleted with this widget's context current.
  releaseGl();
}

void SceneView::releaseGl() {
  if (!renderer_) return;
  makeCurrent();
  painter_.reset();
  renderer_->release();
  renderer_.reset();
  doneCurrent();
}

void SceneView::reportFailure(const QString& message) {
  if (message == render_error_) return;
  render_error_ = message;
  emit renderFailed(message);
}

void SceneView::initializeGL() {
  // Re-initialisation happens when the widget moves to another top-level window.
  if (renderer_) {
    painter_.reset();
    renderer_.reset();
  }
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &SceneView::releaseGl,
          Qt::UniqueConnection);
  auto renderer = std::make_unique<Renderer>();
  try {
    QOpenGLContext* ctx = context();
    renderer->initialize(
        [ctx](const char* name) { return reinterpret_cast<GlProc>(ctx->getProcAddress(name)); });
  } catch (const std::exception& e) {
    reportFailure(QString::fromStdString(e.what()));
    return;
  }
  gl_description_ = QString::fromStdString(renderer->gl_description());
  renderer_ = std::move(renderer);
  painter_stale_ = true;
}

void SceneView::setScene(std::shared_ptr<const Scene> scene) {
  scene_ = std::move(scene);
  painter_stale_ = true;
  fit_pending_ = true;
  content_ = ViewContent{};
  if (scene_) content_.state = initial_world_state(*scene_);
  update();
}

void SceneView::setContent(const ViewContent& content) {
  content_ = content;
  update();
}

void SceneView::setCamera(const Camera& camera) {
  camera_ = camera;
  fit_pending_ = false;
  emit cameraChanged();
  update();
}

double SceneView::aspect() const {
  return width() > 0 && height() > 0 ? double(width()) / height() : 1.0;
}

Aabb SceneView::sceneBounds() {
  if (!scene_) return Aabb{};
  if (painter_) return painter_->focus_bounds(content_.state);
  // Before the first paint there is no painter; the static part frames the scene well enough.
  Aabb b;
  for (const auto& o : scene_->statics) b.extend(o.mesh_O.aabb().transformed(o.X_WO));
  for (const auto& o : scene_->movables) b.extend(o.mesh_O.aabb().transformed(o.X_WO));
  b.extend(scene_->X_WR.translation());
  return b;
}

void SceneView::setCameraPreset(const QString& name) {
  if (!scene_) return;
  try {
    setCamera(camera_preset(name.toStdString(), *scene_, sceneBounds(), aspect()));
  } catch (const Error&) {
    // Unknown names come only from stale menus; keeping the current view is the right answer.
  }
}

void SceneView::fitView() {
  if (!scene_) return;
  camera_.fit(sceneBounds(), aspect());
  fit_pending_ = false;
  emit cameraChanged();
  update();
}

void SceneView::paintGL() {
  if (!renderer_) return;  // initialisation failed; the failure was reported
  try {
    if (painter_stale_) {
      painter_.reset();
      renderer_->release_meshes();
      if (scene_) painter_ = std::make_unique<ScenePainter>(scene_, *renderer_);
      painter_stale_ = false;
    }
    if (fit_pending_ && scene_) {
      camera_ = camera_preset("default", *scene_, sceneBounds(), aspect());
      fit_pending_ = false;
      emit cameraChanged();
    }
    FrameContent frame;
    Aabb bounds;
    if (painter_) {
      compose_frame(*painter_, content_, frame);
      bounds = painter_->bounds(content_.state);
    }
    RenderOptions options = options_;
    options.floor_z = render_options_for(bounds).floor_z;
    const qreal dpr = devicePixelRatioF();
    const RenderTarget target{defaultFramebufferObject(), int(std::lround(width() * dpr)),
                              int(std::lround(height() * dpr))};
    if (target.width > 0 && target.height > 0) renderer_->render(frame, camera_, target, options);
  } catch (const std::exception& e) {
    reportFailure(QString::fromStdString(e.what()));
  }
}

void SceneView::mousePressEvent(QMouseEvent* event) {
  last_mouse_ = event->pos();
  drag_button_ = event->button();
  drag_pans_ = drag_button_ == Qt::RightButton || drag_button_ == Qt::MiddleButton ||
               (drag_button_ == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  event->accept();
}

void SceneView::mouseMoveEvent(QMouseEvent* event) {
  if (drag_button_ == Qt::NoButton) return;
  const QPoint d = event->pos() - last_mouse_;
  last_mouse_ = event->pos();
  if (drag_pans_) {
    camera_.pan(d.x(), d.y(), std::max(height(), 1));
  } else {
    camera_.orbit(-d.x() * kOrbitDegPerPixel, d.y() * kOrbitDegPerPixel);
  }
  emit cameraChanged();
  update();
  event->accept();
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
  drag_button_ = Qt::NoButton;
  event->accept();
}

void SceneView::mouseDoubleClickEvent(QMouseEvent* event) {
  fitView();
  event->accept();
}

void SceneView::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 8.0 / kWheelNotchDeg;
  if (notches != 0) {
    camera_.dolly(std::pow(kWheelZoomPerNotch, notches));
    emit cameraChanged();
    update();
  }
  event->accept();
}

}  // namespace attache::ui
