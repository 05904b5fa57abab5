#include "ui/qt/main_window.h"

#include <QAction>
#include <QBuffer>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QImageWriter>
#include <QLabel>
#include <QListWidget>
#include <QMessageBox>
#include <QSaveFile>
#include <QStatusBar>
#include <QTabWidget>
#include <QTimer>
#include <cmath>
#include <exception>
#include <limits>

#include "core/error.h"
#include "core/scene_loader.h"
#include "ui/qt/distance_worker.h"
#include "ui/qt/goal_panel.h"
#include "ui/qt/joint_panel.h"
#include "ui/qt/plan_panel.h"
#include "ui/qt/plan_worker.h"
#include "ui/qt/recent_scenes.h"
#include "ui/qt/scene_view.h"

namespace attache::ui {

namespace {
constexpr int kStatusMessageMs = 8000;
constexpr int kInitialWidth = 1400, kInitialHeight = 900;  // [px]
constexpr int kPlanDockMaxHeight = 200;                    // [px]
constexpr double kMetresToMm = 1000.0;
// A distance answer later than this marks the status bar's minimum as out of date.
constexpr int kStaleDistanceMs = 400;
const char* const kDefaultSceneRelative = "scenes/tables.yaml";

QString status_text(PlanningStatus s) {
  switch (s) {
    case PlanningStatus::Solved:
      return QObject::tr("Solved");
    case PlanningStatus::NoSolution:
      return QObject::tr("No plan exists");
    case PlanningStatus::TimedOut:
      return QObject::tr("Time limit reached");
    case PlanningStatus::Cancelled:
      return QObject::tr("Cancelled");
    case PlanningStatus::Unavailable:
      return QObject::tr("Planning unavailable");
    case PlanningStatus::Failed:
      return QObject::tr("Planning failed");
  }
  return {};
}
}  // namespace

QString default_scene_path() {
  const QByteArray data = qgetenv("ATTACHE_DATA_DIR");
  const QString root =
      data.isEmpty() ? QStringLiteral(ATTACHE_SOURCE_DIR) : QString::fromLocal8Bit(data);
  return QDir(root).filePath(kDefaultSceneRelative);
}

MainWindow::MainWindow(std::unique_ptr<PlanningBackend> backend, QWidget* parent)
    : QMainWindow(parent),
      backend_(std::move(backend)),
      min_distance_(std::numeric_limits<double>::infinity()) {
  Q_ASSERT(backend_);
  setWindowTitle(tr("Attaché"));
  worker_ = new PlanWorker(*backend_, this);
  distance_worker_ = new DistanceWorker(this);
  buildWidgets();
  buildMenus();
  connect(worker_, &PlanWorker::progressed, goal_panel_, &GoalPanel::showProgress);
  connect(worker_, &PlanWorker::finished, this, &MainWindow::onPlanningFinished);
  connect(distance_worker_, &DistanceWorker::ready, this, &MainWindow::onDistances);
  stale_distance_timer_ = new QTimer(this);
  stale_distance_timer_->setSingleShot(true);
  stale_distance_timer_->setInterval(kStaleDistanceMs);
  connect(stale_distance_timer_, &QTimer::timeout, this, &MainWindow::showMinDistance);
  updateActions();
}

MainWindow::~MainWindow() = default;

void MainWindow::buildWidgets() {
  view_ = new SceneView(this);
  view_->setObjectName("sceneView");
  setCentralWidget(view_);
  connect(view_, &SceneView::renderFailed, this,
          [this](const QString& m) { reportError(tr("Rendering failed"), m); });

  auto* tabs = new QTabWidget(this);
  goal_panel_ = new GoalPanel(tabs);
  goal_panel_->setObjectName("goalPanel");
  joint_panel_ = new JointPanel(tabs);
  joint_panel_->setObjectName("jointPanel");
  tabs->addTab(goal_panel_, tr("Goals"));
  tabs->addTab(joint_panel_, tr("Joints"));
  auto* side = new QDockWidget(tr("Task"), this);
  side->setObjectName("taskDock");
  side->setWidget(tabs);
  side->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::RightDockWidgetArea, side);

  plan_panel_ = new PlanPanel(this);
  plan_panel_->setObjectName("planPanel");
  auto* bottom = new QDockWidget(tr("Plan"), this);
  bottom->setObjectName("planDock");
  bottom->setWidget(plan_panel_);
  bottom->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  addDockWidget(Qt::BottomDockWidgetArea, bottom);

  min_distance_label_ = new QLabel(this);
  min_distance_label_->setObjectName("minDistanceLabel");
  min_distance_label_->setMinimumWidth(260);
  statusBar()->addPermanentWidget(min_distance_label_);

  connect(goal_panel_, &GoalPanel::removeRequested, this, &MainWindow::removeGoal);
  connect(goal_panel_, &GoalPanel::clearRequested, this, &MainWindow::clearGoals);
  connect(goal_panel_, &GoalPanel::planRequested, this, &MainWindow::startPlanning);
  connect(goal_panel_, &GoalPanel::cancelRequested, this, &MainWindow::cancelPlanning);
  connect(joint_panel_, &JointPanel::configurationChanged, this, &MainWindow::onJointsMoved);
  connect(joint_panel_, &JointPanel::resetRequested, this, &MainWindow::onResetJoints);
  connect(plan_panel_, &PlanPanel::timeChanged, this, &MainWindow::onTimeChanged);
  bottom->setMaximumHeight(kPlanDockMaxHeight);
  resize(kInitialWidth, kInitialHeight);
}

bool MainWindow::openScene(const QString& path) {
  if (planning()) {
    reportError(tr("Cannot open a scene"), tr("Cancel the running plan first."));
    return false;
  }
  std::shared_ptr<const Scene> scene;
  QElapsedTimer timer;
  timer.start();
  try {
    scene = std::make_shared<const Scene>(load_scene(path.toStdString()));
  } catch (const std::exception& e) {
    const auto* typed = dynamic_cast<const Error*>(&e);
    last_scene_error_code_ = static_cast<int>(typed ? typed->code() : ExitCode::DataError);
    reportError(tr("Cannot open %1").arg(QFileInfo(path).fileName()),
                QString::fromStdString(e.what()));
    if (!QFileInfo::exists(path)) RecentScenes::remove(path);
    rebuildRecentMenu();
    return false;
  }
  scene_ = std::move(scene);
  scene_path_ = QFileInfo(path).absoluteFilePath();
  last_error_.clear();
  goals_.clear();
  result_.reset();
  preview_step_ = -1;
  segments_.clear();
  min_distance_ = std::numeric_limits<double>::infinity();
  state_ = initial_world_state(*scene_);
  // Each scene states the clearance it needs; an operator's change holds until the next scene.
  options_.safety_distance = scene_->options.safety_distance;
  distance_backend_ = make_distance_backend(scene_);
  distance_worker_->setBackend(distance_backend_);
  view_->setScene(scene_);
  joint_panel_->setRobot(scene_->robot.get(), state_.q);
  plan_panel_->setPlan(nullptr);
  goal_panel_->setGoals(goals_);
  goal_panel_->showOutcome(QString());
  RecentScenes::add(scene_path_);
  setWindowTitle(tr("%1 — Attaché").arg(QString::fromStdString(scene_->name)));
  rebuildRecentMenu();
  rebuildGoalsMenu();
  rebuildCameraMenu();
  updateActions();
  setWorldState(state_);
  showStatus(tr("Opened %1 (%2 objects, %3 places) in %4 s")
                 .arg(scene_path_)
                 .arg(scene_->statics.size() + scene_->movables.size())
                 .arg(scene_->places.size())
                 .arg(timer.elapsed() / 1000.0, 0, 'f', 2));
  emit sceneOpened(scene_path_);
  return true;
}

bool MainWindow::addGoal(const Goal& goal) {
  std::string why;
  if (!add_goal(goals_, goal, &why)) {
    reportError(tr("Goal not added"), QString::fromStdString(why));
    return false;
  }
  goal_panel_->setGoals(goals_);
  goal_panel_->list()->setCurrentRow(goal_panel_->list()->count() - 1);
  showStatus(tr("Goal: %1").arg(QString::fromStdString(goal.label())));
  updateActions();
  return true;
}

void MainWindow::removeGoal(int index) {
  if (index < 0 || index >= int(goals_.size()) || planning()) return;
  goals_.erase(goals_.begin() + index);
  goal_panel_->setGoals(goals_);
  updateActions();
}

void MainWindow::clearGoals() {
  if (planning()) return;
  goals_.clear();
  goal_panel_->setGoals(goals_);
  updateActions();
}

bool MainWindow::planning() const {
  return worker_->running();
}

void MainWindow::setPlanningOptions(const PlanningOptions& options) {
  options_ = options;
  showMinDistance();
  refreshView();
}

void MainWindow::startPlanning() {
  if (planning()) return;
  if (!scene_) return reportError(tr("Cannot plan"), tr("Open a scene first."));
  if (goals_.empty())
    return reportError(tr("Cannot plan"), tr("Add at least one goal from the Goals menu."));
  if (!backend_->available())
    return reportError(tr("Planning unavailable"),
                       QString::fromStdString(backend_->unavailable_reason()));
  plan_panel_->pause();
  goal_panel_->setPlanning(true);
  worker_->start(scene_, goals_, options_);
  showStatus(tr("Planning %1 goal(s)…").arg(goals_.size()));
  updateActions();
}

void MainWindow::cancelPlanning() {
  if (!planning()) return;
  worker_->cancel();
  showStatus(tr("Cancelling…"));
}

void MainWindow::onPlanningFinished(const std::shared_ptr<const PlanningResult>& result) {
  result_ = result;
  goal_panel_->setPlanning(false);
  updateActions();
  const QString what = status_text(result->status);
  if (result->status == PlanningStatus::Solved && result->preview) {
    plan_panel_->setPlan(result->preview);
    const QString outcome = tr("%1: %2 steps, %3 s of motion")
                                .arg(what)
                                .arg(result->preview->num_steps())
                                .arg(result->preview->duration(), 0, 'f', 1);
    goal_panel_->showOutcome(outcome, QString::fromStdString(result->statistics));
    showStatus(outcome);
    plan_panel_->setTime(0);
  } else if (result->status == PlanningStatus::Cancelled) {
    goal_panel_->showOutcome(what);
    showStatus(what);
  } else {
    goal_panel_->showOutcome(what, QString::fromStdString(result->message) +
                                       (result->statistics.empty()
                                            ? QString()
                                            : "\n\n" + QString::fromStdString(result->statistics)));
    reportError(what, QString::fromStdString(result->message));
  }
  emit planningFinished(result->status);
}

bool MainWindow::exportScreenshot(const QString& path) {
  const QImage image = view_->grabFramebuffer();
  // Encoded in memory, then written through a temporary file and a rename, like plan export: a
  // failed write leaves no partial image and an existing file untouched. Not encoded straight
  // into the file: when that write fails (a full disk; the GUI test's file-size limit), Qt
  // 5.15's PNG handler leaks a buffer it allocated inside QImageWriter::write (5200 bytes for
  // the test's view; LeakSanitizer, traced in docs/robustness.md).
  QByteArray encoded;
  QBuffer buffer(&encoded);
  buffer.open(QIODevice::WriteOnly);
  QImageWriter writer(&buffer, QFileInfo(path).suffix().toLower().toLatin1());
  QSaveFile file(path);
  if (image.isNull() || !writer.write(image) || !file.open(QIODevice::WriteOnly) ||
      file.write(encoded) != encoded.size() || !file.commit()) {
    const QString why =
        writer.error() != QImageWriter::UnknownError ? writer.errorString() : file.errorString();
    reportError(tr("Screenshot not saved"),
                image.isNull() ? tr("The view has no image yet.") : tr("%1: %2").arg(path, why));
    return false;
  }
  showStatus(tr("Saved %1 (%2×%3)").arg(path).arg(image.width()).arg(image.height()));
  return true;
}

bool MainWindow::exportPlan(const QString& path, PlanFileFormat format) {
  if (!result_ || result_->status != PlanningStatus::Solved) {
    reportError(tr("Plan not exported"), tr("There is no plan yet."));
    return false;
  }
  const std::string& text = format == PlanFileFormat::Json ? result_->plan_json : result_->plan_ipc;
  QSaveFile file(path);  // writes a temporary file and renames it: no partial output
  if (!file.open(QIODevice::WriteOnly) ||
      file.write(text.data(), qint64(text.size())) != qint64(text.size()) || !file.commit()) {
    reportError(tr("Plan not exported"), tr("%1: %2").arg(path, file.errorString()));
    return false;
  }
  showStatus(tr("Exported the plan to %1").arg(path));
  return true;
}

void MainWindow::reportError(const QString& title, const QString& message) {
  last_error_ = message;
  statusBar()->showMessage(title + ": " + message, kStatusMessageMs);
  // Non-modal: the event loop (and a scripted test) keeps running while the box is open.
  auto* box = new QMessageBox(QMessageBox::Warning, title, message, QMessageBox::Ok, this);
  box->setObjectName("errorBox");
  box->setAttribute(Qt::WA_DeleteOnClose);
  box->setModal(false);
  box->show();
}

void MainWindow::showStatus(const QString& message) {
  statusBar()->showMessage(message, kStatusMessageMs);
}

void MainWindow::setWorldState(const WorldState& state) {
  state_ = state;
  if (distances_action_->isChecked()) {
    distance_serial_ = 0;
    distance_worker_->request(state_);
    distances_pending_ = true;
    if (!stale_distance_timer_->isActive()) stale_distance_timer_->start();
  }
  showMinDistance();
  refreshView();
}

void MainWindow::refreshView() {
  if (!scene_) return;
  ViewContent content;
  content.state = state_;
  content.scene_style.xray_statics = xray_action_->isChecked();
  content.scene_style.object_labels = labels_action_->isChecked();
  content.scene_style.place_labels = labels_action_->isChecked();
  for (const auto& g : goals_) content.scene_style.highlighted_places.push_back(g.place);
  content.show_distances = distances_action_->isChecked() && distance_backend_->available();
  content.distances = segments_;
  content.distance_style.safety_distance = options_.safety_distance;
  content.distance_style.labels = distance_labels_action_->isChecked();
  content.plan = plan_panel_->plan();
  content.trajectory_step = preview_step_;
  view_->setContent(content);
}

void MainWindow::onTimeChanged(double t, int step) {
  const auto& plan = plan_panel_->plan();
  if (!plan) return;
  preview_step_ = step;
  const WorldState state = plan->state_at(t);
  joint_panel_->showConfiguration(state.q);
  setWorldState(state);
}

void MainWindow::onJointsMoved(const Eigen::VectorXd& q) {
  WorldState state = state_;
  state.q = q;
  setWorldState(state);
}

void MainWindow::onResetJoints() {
  if (!scene_) return;
  plan_panel_->pause();
  preview_step_ = -1;
  const WorldState state = initial_world_state(*scene_);
  joint_panel_->showConfiguration(state.q);
  setWorldState(state);
}

void MainWindow::onDistances(quint64 serial, const std::vector<DistanceSegment>& segments) {
  segments_ = segments;
  distance_serial_ = serial;
  distances_pending_ = false;
  stale_distance_timer_->stop();
  min_distance_ = min_distance(segments_);
  showMinDistance();
  refreshView();
  emit distancesUpdated(min_distance_);
}

void MainWindow::showMinDistance() {
  if (!scene_ || !distance_backend_) return min_distance_label_->clear();
  if (!distance_backend_->available()) {
    min_distance_label_->setText(tr("Distances unavailable"));
    min_distance_label_->setToolTip(
        QString::fromStdString(distance_backend_->unavailable_reason()));
    min_distance_label_->setStyleSheet(QString());
    return;
  }
  if (!std::isfinite(min_distance_)) {
    min_distance_label_->setText(distances_action_->isChecked() ? tr("Min distance: —")
                                                                : QString());
    min_distance_label_->setStyleSheet(QString());
    return;
  }
  QString pair;
  for (const auto& s : segments_) {
    if (s.distance == min_distance_) {
      pair = QString(" (%1 – %2)").arg(QString::fromStdString(s.a), QString::fromStdString(s.b));
      break;
    }
  }
  const bool unsafe = min_distance_ < options_.safety_distance;
  // Zero means touching or penetrating: say so rather than leave "0 mm" to interpretation.
  const QString contact = min_distance_ <= 0 ? tr(" — in contact") : QString();
  // Slow answers (penetrating meshes need exact distances) leave the previous state's lines up.
  const bool stale = distances_pending_ && !stale_distance_timer_->isActive();
  min_distance_label_->setText(tr("Min distance: %1%2%3%4")
                                   .arg(QString::fromStdString(format_distance(min_distance_)),
                                        contact, pair, stale ? tr(" — updating…") : QString()));
  min_distance_label_->setToolTip(
      tr("Safety distance %1 mm").arg(options_.safety_distance * kMetresToMm, 0, 'f', 1));
  min_distance_label_->setStyleSheet(
      unsafe ? "QLabel { color: white; background: #c62828; padding: 0 6px; }"
             : "QLabel { padding: 0 6px; }");
  min_distance_label_->setProperty("unsafe", unsafe);
}

void MainWindow::closeEvent(QCloseEvent* event) {
  // The worker's destructor waits for the planner; the backend's cancel contract bounds that.
  if (planning()) worker_->cancel();
  event->accept();
}

}  // namespace attache::ui
