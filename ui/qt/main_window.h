#pragma once
// The operator application's main window: the 3-D view in the middle, goals and joint sliders
// on the right, the plan's steps and playback below, the minimum distance in the status bar.
// Menus: File (open, recent, export screenshot / plan), View (camera presets, fit, overlays),
// Goals (built from the scene), Planning (plan, cancel, options).
//
// Everything slow runs off the GUI thread (planning in PlanWorker, distance queries in
// DistanceWorker). Errors are shown in non-modal message boxes and the status bar and recorded
// in lastError(), so scripted tests never wait on a dialog.

#include <QMainWindow>
#include <QString>
#include <memory>
#include <vector>

#include "core/scene.h"
#include "ui/distance_backend.h"
#include "ui/goal.h"
#include "ui/planning_backend.h"
#include "ui/world_state.h"

class QAction;
class QLabel;
class QMenu;

namespace attache::ui {

class DistanceWorker;
class GoalPanel;
class JointPanel;
class PlanPanel;
class PlanWorker;
class SceneView;

/// The bundled default scene: $ATTACHE_DATA_DIR/scenes/tables.yaml, else the source tree's.
QString default_scene_path();

enum class PlanFileFormat { Json, Ipc };

class MainWindow : public QMainWindow {
  Q_OBJECT

 public:
  /// `backend` plans for the Plan action (make_planning_backend() in the application; tests
  /// may pass their own). Opens no scene; call openScene().
  explicit MainWindow(std::unique_ptr<PlanningBackend> backend, QWidget* parent = nullptr);
  ~MainWindow() override;

  /// Loads `path`; on failure keeps the current scene, reports the error and returns false.
  /// Refused (false) while planning.
  bool openScene(const QString& path);
  const std::shared_ptr<const Scene>& scene() const { return scene_; }
  QString scenePath() const { return scene_path_; }

  const std::vector<Goal>& goals() const { return goals_; }
  /// Adds a goal by the Goals-menu rules (add_goal); reports and returns false if refused.
  bool addGoal(const Goal& goal);
  void removeGoal(int index);
  void clearGoals();

  /// Starts planning the goals (reports why not when there are none, the backend is
  /// unavailable, or a plan is running).
  void startPlanning();
  void cancelPlanning();
  bool planning() const;
  const PlanningOptions& planningOptions() const { return options_; }
  void setPlanningOptions(const PlanningOptions& options);
  /// The last finished planning run (nullptr before the first).
  const std::shared_ptr<const PlanningResult>& lastResult() const { return result_; }

  /// Writes the view as PNG (any Qt image format by suffix). Reports and returns false on error.
  bool exportScreenshot(const QString& path);
  /// Writes the last plan. Reports and returns false without a plan or on I/O errors.
  bool exportPlan(const QString& path, PlanFileFormat format);

  /// The world shown now (plan playback or the operator's joint moves).
  const WorldState& worldState() const { return state_; }
  /// Smallest distance of the last distance query (+inf before one or without distances).
  double minDistance() const { return min_distance_; }
  /// The most recent error message ("" if none since the last scene load).
  QString lastError() const { return last_error_; }
  /// The exit code of the last failed openScene (core/error.h; DataError when not typed).
  int lastSceneErrorCode() const { return last_scene_error_code_; }

  SceneView* sceneView() const { return view_; }
  GoalPanel* goalPanel() const { return goal_panel_; }
  JointPanel* jointPanel() const { return joint_panel_; }
  PlanPanel* planPanel() const { return plan_panel_; }
  QLabel* minDistanceLabel() const { return min_distance_label_; }
  QMenu* goalsMenu() const { return goals_menu_; }
  const PlanWorker* planWorker() const { return worker_; }

 signals:
  void sceneOpened(const QString& path);
  void planningFinished(attache::ui::PlanningStatus status);
  /// A distance query for the current state came back.
  void distancesUpdated(double min_distance);

 protected:
  void closeEvent(class QCloseEvent* event) override;

 private:
  // main_window_menus.cpp
  void buildMenus();
  void rebuildRecentMenu();
  void rebuildGoalsMenu();
  void rebuildCameraMenu();
  void updateActions();
  void openSceneDialog();
  void exportScreenshotDialog();
  void exportPlanDialog(PlanFileFormat format);
  void editPlanningOptions();
  void showAbout();

  // main_window.cpp
  void buildWidgets();
  void reportError(const QString& title, const QString& message);
  void showStatus(const QString& message);
  void setWorldState(const WorldState& state);
  void refreshView();
  void onTimeChanged(double t, int step);
  void onJointsMoved(const Eigen::VectorXd& q);
  void onResetJoints();
  void onDistances(quint64 serial, const std::vector<DistanceSegment>& segments);
  void onPlanningFinished(const std::shared_ptr<const PlanningResult>& result);
  void showMinDistance();

  std::unique_ptr<PlanningBackend> backend_;
  std::shared_ptr<const DistanceBackend> distance_backend_;
  std::shared_ptr<const Scene> scene_;
  QString scene_path_;
  std::vector<Goal> goals_;
  PlanningOptions options_;
  std::shared_ptr<const PlanningResult> result_;
  WorldState state_;
  int preview_step_ = -1;
  std::vector<DistanceSegment> segments_;
  quint64 distance_serial_ = 0;
  /// A distance query for the shown state is still running (its lines are the previous state's).
  bool distances_pending_ = false;
  class QTimer* stale_distance_timer_ = nullptr;
  double min_distance_;
  QString last_error_;
  int last_scene_error_code_ = 0;

  SceneView* view_ = nullptr;
  GoalPanel* goal_panel_ = nullptr;
  JointPanel* joint_panel_ = nullptr;
  PlanPanel* plan_panel_ = nullptr;
  QLabel* min_distance_label_ = nullptr;
  PlanWorker* worker_ = nullptr;
  DistanceWorker* distance_worker_ = nullptr;

  QMenu* recent_menu_ = nullptr;
  QMenu* goals_menu_ = nullptr;
  QMenu* camera_menu_ = nullptr;
  QAction* open_action_ = nullptr;
  QAction* export_json_action_ = nullptr;
  QAction* export_ipc_action_ = nullptr;
  QAction* plan_action_ = nullptr;
  QAction* cancel_action_ = nullptr;
  QAction* distances_action_ = nullptr;
  QAction* distance_labels_action_ = nullptr;
  QAction* xray_action_ = nullptr;
  QAction* labels_action_ = nullptr;
};

}  // namespace attache::ui
