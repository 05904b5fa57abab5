#pragma once
// The 3-D view of the operator application: hosts the shared Renderer in a QOpenGLWidget and
// turns mouse input into camera motion. Left drag orbits, right or middle drag (or
// Shift+left) pans, the wheel zooms, a double click fits the view.

#include <QOpenGLWidget>
#include <QPoint>
#include <memory>

#include "ui/camera.h"
#include "ui/view_content.h"

namespace attache::ui {

class Renderer;
class ScenePainter;

class SceneView : public QOpenGLWidget {
  Q_OBJECT

 public:
  explicit SceneView(QWidget* parent = nullptr);
  ~SceneView() override;

  /// Shows a new scene (meshes are uploaded on the next paint) and fits the view to it.
  void setScene(std::shared_ptr<const Scene> scene);
  /// What to draw; repaints.
  void setContent(const ViewContent& content);
  const ViewContent& content() const { return content_; }

  const Camera& camera() const { return camera_; }
  void setCamera(const Camera& camera);
  /// A named preset of the current scene (camera_preset_names()); unknown names are ignored.
  void setCameraPreset(const QString& name);
  /// Keeps the direction, frames the whole scene.
  void fitView();

  RenderOptions& renderOptions() { return options_; }

  /// Empty until the GL context works; then "OpenGL x.y on <renderer>".
  QString glDescription() const { return gl_description_; }
  /// Non-empty when OpenGL could not be initialised or a frame failed.
  QString renderError() const { return render_error_; }

  QSize sizeHint() const override { return QSize(960, 720); }
  QSize minimumSizeHint() const override { return QSize(240, 180); }

 signals:
  /// Emitted once per distinct failure (GL too old, shader errors, ...).
  void renderFailed(const QString& message);
  /// The camera moved (mouse, preset, fit).
  void cameraChanged();

 protected:
  void initializeGL() override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void releaseGl();
  void reportFailure(const QString& message);
  Aabb sceneBounds();
  double aspect() const;

  std::unique_ptr<Renderer> renderer_;
  std::unique_ptr<ScenePainter> painter_;
  std::shared_ptr<const Scene> scene_;
  bool painter_stale_ = false;
  bool fit_pending_ = false;
  ViewContent content_;
  Camera camera_;
  RenderOptions options_;
  QString gl_description_;
  QString render_error_;
  QPoint last_mouse_;
  Qt::MouseButton drag_button_ = Qt::NoButton;
  bool drag_pans_ = false;
};

}  // namespace attache::ui
