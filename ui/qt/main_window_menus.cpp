// MainWindow's menus and the dialogs behind them.

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QListWidget>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStandardPaths>
#include <limits>

#include "ui/qt/goal_panel.h"
#include "ui/qt/main_window.h"
#include "ui/qt/plan_panel.h"
#include "ui/qt/planning_dialog.h"
#include "ui/qt/recent_scenes.h"
#include "ui/qt/scene_view.h"

namespace attache::ui {

void MainWindow::buildMenus() {
  QMenu* file = menuBar()->addMenu(tr("&File"));
  open_action_ =
      file->addAction(tr("&Open scene…"), this, &MainWindow::openSceneDialog, QKeySequence::Open);
  open_action_->setObjectName("openSceneAction");
  recent_menu_ = file->addMenu(tr("Open &recent"));
  recent_menu_->setObjectName("recentMenu");
  file->addSeparator();
  QAction* shot =
      file->addAction(tr("Export &screenshot…"), this, &MainWindow::exportScreenshotDialog,
                      QKeySequence(Qt::CTRL | Qt::Key_E));
  shot->setObjectName("exportScreenshotAction");
  QMenu* export_plan = file->addMenu(tr("Export &plan"));
  export_json_action_ = export_plan->addAction(tr("As &JSON (plan.json)…"), this,
                                               [this] { exportPlanDialog(PlanFileFormat::Json); });
  export_json_action_->setObjectName("exportPlanJsonAction");
  export_ipc_action_ = export_plan->addAction(tr("As &IPC text (TFD/M format)…"), this,
                                              [this] { exportPlanDialog(PlanFileFormat::Ipc); });
  export_ipc_action_->setObjectName("exportPlanIpcAction");
  file->addSeparator();
  file->addAction(tr("&Quit"), this, &QWidget::close, QKeySequence::Quit);

  QMenu* view = menuBar()->addMenu(tr("&View"));
  camera_menu_ = view->addMenu(tr("&Camera"));
  camera_menu_->setObjectName("cameraMenu");
  view->addAction(tr("&Fit view"), view_, &SceneView::fitView, QKeySequence(Qt::Key_F))
      ->setObjectName("fitViewAction");
  view->addSeparator();
  distances_action_ = view->addAction(tr("&Distance lines"));
  distances_action_->setObjectName("distancesAction");
  distances_action_->setCheckable(true);
  distances_action_->setChecked(true);
  distances_action_->setShortcut(QKeySequence(Qt::Key_D));
  connect(distances_action_, &QAction::toggled, this, [this](bool on) {
    segments_.clear();
    min_distance_ = std::numeric_limits<double>::infinity();
    showMinDistance();
    setWorldState(state_);
  });
  distance_labels_action_ = view->addAction(tr("Distance &labels"));
  distance_labels_action_->setCheckable(true);
  connect(distance_labels_action_, &QAction::toggled, this, [this] { refreshView(); });
  labels_action_ = view->addAction(tr("&Object and place labels"));
  labels_action_->setCheckable(true);
  connect(labels_action_, &QAction::toggled, this, [this] { refreshView(); });
  xray_action_ = view->addAction(tr("&X-ray static objects"));
  xray_action_->setCheckable(true);
  xray_action_->setShortcut(QKeySequence(Qt::Key_X));
  connect(xray_action_, &QAction::toggled, this, [this] { refreshView(); });

  goals_menu_ = menuBar()->addMenu(tr("&Goals"));
  goals_menu_->setObjectName("goalsMenu");
  connect(goals_menu_, &QMenu::aboutToShow, this, [this] {
    for (QAction* a : goals_menu_->actions()) {
      if (a->objectName() == "removeGoalAction")
        a->setEnabled(goal_panel_->list()->currentRow() >= 0);
      else if (a->objectName() == "clearGoalsAction")
        a->setEnabled(!goals_.empty());
    }
  });

  QMenu* plan = menuBar()->addMenu(tr("&Planning"));
  plan_action_ = plan->addAction(tr("&Plan"), this, &MainWindow::startPlanning,
                                 QKeySequence(Qt::CTRL | Qt::Key_P));
  plan_action_->setObjectName("planAction");
  cancel_action_ = plan->addAction(tr("&Cancel"), this, &MainWindow::cancelPlanning,
                                   QKeySequence(Qt::Key_Escape));
  cancel_action_->setObjectName("cancelAction");
  plan->addSeparator();
  plan->addAction(tr("&Options…"), this, &MainWindow::editPlanningOptions)
      ->setObjectName("planningOptionsAction");
  plan->addSeparator();
  QAction* play = plan->addAction(tr("Play / pause"), this, [this] {
    plan_panel_->playing() ? plan_panel_->pause() : plan_panel_->play();
  });
  play->setShortcut(QKeySequence(Qt::Key_Space));

  QMenu* help = menuBar()->addMenu(tr("&Help"));
  help->addAction(tr("&About Attaché"), this, &MainWindow::showAbout);

  rebuildRecentMenu();
  rebuildGoalsMenu();
  rebuildCameraMenu();
}

void MainWindow::rebuildRecentMenu() {
  recent_menu_->clear();
  const QStringList entries = RecentScenes::list();
  for (const QString& path : entries) {
    QAction* a = recent_menu_->addAction(QFileInfo(path).fileName(), this,
                                         [this, path] { openScene(path); });
    a->setToolTip(path);
    a->setStatusTip(path);
  }
  if (entries.isEmpty()) recent_menu_->addAction(tr("(none)"))->setEnabled(false);
  recent_menu_->addSeparator();
  recent_menu_->addAction(tr("Clear list"), this, [this] {
    RecentScenes::clear();
    rebuildRecentMenu();
  });
}

void MainWindow::rebuildGoalsMenu() {
  goals_menu_->clear();
  if (!scene_) {
    goals_menu_->addAction(tr("(no scene)"))->setEnabled(false);
    return;
  }
  const std::vector<Goal> possible = possible_goals(*scene_);
  // One submenu per movable object, in scene order, so long place lists stay browsable.
  QMenu* sub = nullptr;
  std::string current;
  for (const Goal& g : possible) {
    if (!sub || g.object != current) {
      current = g.object;
      sub = goals_menu_->addMenu(QString::fromStdString(g.object));
      sub->setObjectName(QString::fromStdString("goalsMenu_" + g.object));
    }
    QAction* a = sub->addAction(QString::fromStdString(g.label()), this, [this, g] { addGoal(g); });
    a->setObjectName(QString::fromStdString("goal:" + g.object + ":" + g.place));
    a->setToolTip(QString::fromStdString(g.atom()));
  }
  goals_menu_->addSeparator();
  goals_menu_
      ->addAction(tr("Remove selected goal"), this,
                  [this] { removeGoal(goal_panel_->list()->currentRow()); })
      ->setObjectName("removeGoalAction");
  goals_menu_->addAction(tr("Clear goals"), this, &MainWindow::clearGoals)
      ->setObjectName("clearGoalsAction");
}

void MainWindow::rebuildCameraMenu() {
  camera_menu_->clear();
  if (!scene_) return;
  for (const std::string& name : camera_preset_names(*scene_)) {
    const QString n = QString::fromStdString(name);
    camera_menu_->addAction(n, view_, [this, n] { view_->setCameraPreset(n); })
        ->setObjectName("camera:" + n);
  }
}

void MainWindow::updateActions() {
  const bool busy = planning();
  const bool solved = result_ && result_->status == PlanningStatus::Solved;
  open_action_->setEnabled(!busy);
  recent_menu_->setEnabled(!busy);
  goals_menu_->setEnabled(!busy && scene_ != nullptr);
  export_json_action_->setEnabled(solved && !result_->plan_json.empty());
  export_ipc_action_->setEnabled(solved && !result_->plan_ipc.empty());
  plan_action_->setEnabled(!busy && scene_ && !goals_.empty());
  cancel_action_->setEnabled(busy);
}

void MainWindow::openSceneDialog() {
  const QString dir = scene_path_.isEmpty() ? QFileInfo(default_scene_path()).absolutePath()
                                            : QFileInfo(scene_path_).absolutePath();
  const QString path = QFileDialog::getOpenFileName(this, tr("Open scene"), dir,
                                                    tr("Scenes (*.yaml *.yml);;All files (*)"));
  if (!path.isEmpty()) openScene(path);
}

namespace {
const char* const kExportDirKey = "exportDirectory";

/// Where exports go: the folder of the last export, else Documents (else home), never the
/// scene's folder (usually the source or install tree).
QString export_directory() {
  const QString last = QSettings().value(kExportDirKey).toString();
  if (!last.isEmpty() && QFileInfo(last).isDir()) return last;
  const QString docs = QStandardPaths::writableLocation(QStandardPaths::DocumentsLocation);
  return !docs.isEmpty() && QFileInfo(docs).isDir() ? docs : QDir::homePath();
}

void remember_export_directory(const QString& file) {
  QSettings().setValue(kExportDirKey, QFileInfo(file).absolutePath());
}
}  // namespace

void MainWindow::exportScreenshotDialog() {
  const QString base = scene_ ? QString::fromStdString(scene_->name) : QStringLiteral("attache");
  const QString path = QFileDialog::getSaveFileName(
      this, tr("Export screenshot"), QDir(export_directory()).filePath(base + ".png"),
      tr("PNG images (*.png);;JPEG images (*.jpg)"));
  if (!path.isEmpty() && exportScreenshot(path)) remember_export_directory(path);
}

void MainWindow::exportPlanDialog(PlanFileFormat format) {
  const bool json = format == PlanFileFormat::Json;
  const QString base = scene_ ? QString::fromStdString(scene_->name) : QStringLiteral("attache");
  const QString suggested =
      QDir(export_directory()).filePath(base + (json ? "-plan.json" : "-plan.ipc"));
  const QString path =
      QFileDialog::getSaveFileName(this, tr("Export plan"), suggested,
                                   json ? tr("JSON (*.json)") : tr("IPC text (*.ipc *.txt)"));
  if (!path.isEmpty() && exportPlan(path, format)) remember_export_directory(path);
}

void MainWindow::editPlanningOptions() {
  auto* dialog = new PlanningDialog(options_, this);
  dialog->setObjectName("planningDialog");
  dialog->setAttribute(Qt::WA_DeleteOnClose);
  connect(dialog, &QDialog::accepted, this,
          [this, dialog] { setPlanningOptions(dialog->options()); });
  dialog->open();
}

void MainWindow::showAbout() {
  QString gl = view_->glDescription();
  if (gl.isEmpty()) gl = tr("OpenGL not initialised: %1").arg(view_->renderError());
  QString planner = backend_->available() ? tr("available")
                                          : QString::fromStdString(backend_->unavailable_reason());
  QMessageBox::about(
      this, tr("About Attaché"),
      tr("<b>Attaché</b> %1<br>Integrated symbolic and geometric planning for mobile "
         "manipulation.<br><br>%2<br>Planner: %3")
          .arg(QApplication::applicationVersion(), gl.toHtmlEscaped(), planner.toHtmlEscaped()));
}

}  // namespace attache::ui
