// The operator application under a real (or virtual, Xvfb) display, driven like a person
// would: open a scene, add a goal from the Goals menu, plan, select a step, scrub the
// timeline, move a joint by hand; assertions on widget state and on frames grabbed from the
// GL view. Registered in CTest as ui_gui (tests/ui/run_gui_test.sh adds xvfb-run).
//
// Planning: when this build links a planner, the main flow uses it. Otherwise it uses
// ScriptedBackend below, a test double that replays a fixed two-step preview (so the GUI's
// plan flow is still exercised), and a separate test checks that the real backend's
// "unavailable" answer reaches the operator instead of a fake plan.

#include <sys/resource.h>

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QProgressBar>
#include <QPushButton>
#include <QScrollBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTextEdit>
#include <QtTest>
#include <chrono>
#include <cmath>
#include <thread>

#include "tests/robustness/file_size_limit.h"
#include "tests/ui/screenshot_fixtures.h"
#include "ui/planning_backend.h"
#include "ui/qt/gl_driver_pin.h"
#include "ui/qt/goal_panel.h"
#include "ui/qt/joint_panel.h"
#include "ui/qt/main_window.h"
#include "ui/qt/plan_panel.h"
#include "ui/qt/plan_worker.h"
#include "ui/qt/planning_dialog.h"
#include "ui/qt/scene_view.h"

Q_DECLARE_METATYPE(attache::ui::PlanningStatus)

using namespace attache;
using namespace attache::ui;

namespace {

constexpr int kPlanTimeoutMs = 120000;
#if defined(ATTACHE_SANITIZED) || defined(__SANITIZE_ADDRESS__)
// ASan+UBSan builds run the planner several times slower (docs/robustness.md: 406 ms measured
// at load ~6), so the latency bound scales by that build's slowdown instead of being dropped.
constexpr int kSanitizerSlowdown = 4;
#else
constexpr int kSanitizerSlowdown = 1;
#endif
constexpr int kCancelBoundMs = 200 * kSanitizerSlowdown;
constexpr int kCancelGuiBoundMs = 5000;
/// Longest wait for the real planner's first search report (it returns as soon as one comes).
constexpr int kRealPlannerRunMs = 5000;

/// Test double: "plans" for `work_ms` in small slices (reporting progress, honouring cancel)
/// and returns the fixed demo preview of the scene.
class ScriptedBackend final : public PlanningBackend {
 public:
  explicit ScriptedBackend(int work_ms) : work_ms_(work_ms) {}
  bool available() const override { return true; }
  std::string unavailable_reason() const override { return {}; }
  PlanningResult plan(std::shared_ptr<const Scene> scene, const std::vector<Goal>& goals,
                      const PlanningOptions&, const std::atomic<bool>& cancel,
                      const std::function<void(const PlanningProgress&)>& progress) override {
    constexpr int kSliceMs = 10;
    PlanningResult r;
    for (int t = 0; t < work_ms_; t += kSliceMs) {
      if (cancel) {
        r.status = PlanningStatus::Cancelled;
        return r;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(kSliceMs));
      progress(
          {"scripted", std::uint64_t(t), std::uint64_t(t / 10), t / 1000.0, double(t) / work_ms_});
    }
    r.status = PlanningStatus::Solved;
    r.preview = testing::demo_preview(scene);
    r.plan_json = "{\"goal\": \"" + goal_formula(goals) + "\"}\n";
    r.plan_ipc = "(demo-reach)\n(demo-return)\n";
    return r;
  }

 private:
  int work_ms_;
};

QAction* find_action(QMenu* menu, const QString& name) {
  for (QAction* a : menu->findChildren<QAction*>(name)) return a;
  // Actions live in submenus; findChildren on the menu covers them, but search the tree too.
  for (QMenu* sub : menu->findChildren<QMenu*>())
    for (QAction* a : sub->actions())
      if (a->objectName() == name) return a;
  return nullptr;
}

QString out_dir() {
  QDir().mkpath(ATTACHE_SCREENSHOT_OUT);
  return QString(ATTACHE_SCREENSHOT_OUT);
}

/// Share of pixels that differ by more than `tol` in some channel.
double differing_fraction(const QImage& a, const QImage& b, int tol = 16) {
  if (a.size() != b.size()) return 1.0;
  const QImage x = a.convertToFormat(QImage::Format_RGB32),
               y = b.convertToFormat(QImage::Format_RGB32);
  long n = 0;
  for (int r = 0; r < x.height(); ++r)
    for (int c = 0; c < x.width(); ++c) {
      const QRgb p = x.pixel(c, r), q = y.pixel(c, r);
      if (std::abs(qRed(p) - qRed(q)) > tol || std::abs(qGreen(p) - qGreen(q)) > tol ||
          std::abs(qBlue(p) - qBlue(q)) > tol)
        ++n;
    }
  return double(n) / (double(x.width()) * x.height());
}

}  // namespace

class GuiTest : public QObject {
  Q_OBJECT

 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void openAddGoalPlanSelectScrub() {
    auto real = make_planning_backend();
    const bool real_planner = real->available();
    MainWindow w(real_planner ? std::move(real) : std::make_unique<ScriptedBackend>(400));
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openScene(default_scene_path()));
    QCOMPARE(QString::fromStdString(w.scene()->name), QString("tables"));
    QTRY_VERIFY(!w.sceneView()->glDescription().isEmpty());
    QVERIFY2(w.sceneView()->renderError().isEmpty(), qPrintable(w.sceneView()->renderError()));

    // Goals menu: "Put red_box on table2_p1".
    QAction* put = find_action(w.goalsMenu(), "goal:red_box:table2_p1");
    QVERIFY(put);
    QCOMPARE(put->text(), QString("Put red_box on table2_p1"));
    put->trigger();
    QCOMPARE(int(w.goals().size()), 1);
    QCOMPARE(w.goalPanel()->list()->count(), 1);
    QCOMPARE(w.goalPanel()->list()->item(0)->text(), QString("Put red_box on table2_p1"));
    QVERIFY(w.goalPanel()->planButton()->isEnabled());

    const QImage before = w.sceneView()->grabFramebuffer();
    QVERIFY(!before.isNull());

    // Plan, with progress while it runs.
    QSignalSpy finished(&w, &MainWindow::planningFinished);
    QTest::mouseClick(w.goalPanel()->planButton(), Qt::LeftButton);
    QVERIFY(w.planning());
    QVERIFY(w.goalPanel()->cancelButton()->isEnabled());
    QVERIFY(w.goalPanel()->progressBar()->isVisible());
    QVERIFY(finished.wait(kPlanTimeoutMs));
    QVERIFY(!w.planning());
    QVERIFY2(w.lastResult() && w.lastResult()->status == PlanningStatus::Solved,
             qPrintable(w.lastError()));
    const auto plan = w.planPanel()->plan();
    QVERIFY(plan && plan->num_steps() >= 2);
    QCOMPARE(w.planPanel()->stepList()->count(), plan->num_steps());
    QVERIFY(w.planPanel()->timeline()->isEnabled());

    // Select the second step: the timeline jumps to its start and its trajectory is previewed.
    w.planPanel()->stepList()->setCurrentRow(1);
    QCOMPARE(w.planPanel()->time(), plan->step_start(1));
    QCOMPARE(w.sceneView()->content().trajectory_step, 1);

    // Scrub to the middle of the first step: arm and joint sliders follow the plan.
    const double t = plan->step_start(0) + 0.5 * plan->step_duration(0);
    w.planPanel()->timeline()->setValue(int(std::lround(t * PlanPanel::kTicksPerSecond)));
    QCOMPARE(w.planPanel()->selectedStep(), 0);
    const Eigen::VectorXd q = plan->state_at(w.planPanel()->time()).q;
    QVERIFY((w.worldState().q - q).norm() < 1e-9);
    QVERIFY((w.jointPanel()->configuration() - q).norm() < 1e-3);
    const QImage mid = w.sceneView()->grabFramebuffer();
    QCOMPARE(mid.size(), before.size());
    QVERIFY2(differing_fraction(mid, before) > 0.01, "the grabbed frame shows the moved arm");

    // Distance lines follow, and the status bar shows the minimum.
    QTRY_VERIFY(w.minDistanceLabel()->text().startsWith("Min distance: "));
    QVERIFY(std::isfinite(w.minDistance()));

    w.grab().save(out_dir() + "/gui_window_planned.png");
    QTemporaryDir tmp;
    QVERIFY(w.exportScreenshot(tmp.filePath("view.png")));
    QVERIFY(QImage(tmp.filePath("view.png")).size() == mid.size());
    QVERIFY(w.exportPlan(tmp.filePath("plan.json"), PlanFileFormat::Json));
    QVERIFY(QFileInfo(tmp.filePath("plan.json")).size() > 0);
  }

  /// The safety distance of Planning > Options reaches the planner: with 15 mm the plan keeps
  /// 15 mm (less the validator's 1 mm tolerance); the scene's 10 mm gives this goal a plan with
  /// about 13 mm of clearance, so a planner still using the scene's value fails here.
  void safetyDistanceOptionReachesThePlanner() {
    auto real = make_planning_backend();
    if (!real->available()) QSKIP("this build links no planner");
    MainWindow w(std::move(real));
    w.show();
    QVERIFY(w.openScene(default_scene_path()));
    QCOMPARE(w.planningOptions().safety_distance, w.scene()->options.safety_distance);
    constexpr double kSafetyMm = 15.0, kToleranceMm = 1.0;
    {
      PlanningDialog dialog(w.planningOptions(), &w);
      auto* safety = dialog.findChild<QDoubleSpinBox*>("safetyDistance");
      QVERIFY(safety);
      QCOMPARE(safety->value(), w.scene()->options.safety_distance * 1000.0);
      safety->setValue(kSafetyMm);
      w.setPlanningOptions(dialog.options());
    }
    QCOMPARE(w.planningOptions().safety_distance, kSafetyMm / 1000.0);
    QVERIFY(w.addGoal({"red_box", "table2_p1"}));
    QSignalSpy finished(&w, &MainWindow::planningFinished);
    w.startPlanning();
    QVERIFY(finished.wait(kPlanTimeoutMs));
    const auto& r = w.lastResult();
    QVERIFY2(r && r->status == PlanningStatus::Solved, qPrintable(w.lastError()));
    QCOMPARE(r->safety_distance, kSafetyMm / 1000.0);
    QVERIFY2(r->min_clearance >= (kSafetyMm - kToleranceMm) / 1000.0,
             qPrintable(QString::number(r->min_clearance * 1000.0) + " mm"));
    QVERIFY(w.goalPanel()->statistics()->isVisible());
    QVERIFY(w.goalPanel()->statistics()->toPlainText().contains("Safety distance: 15 mm"));
    // The whole text shows without scrolling (it used to be cut off under the buttons).
    QTextEdit* stats = w.goalPanel()->statistics();
    QTRY_VERIFY(stats->document()->size().height() <= stats->viewport()->height() + 1);
    QVERIFY(!stats->verticalScrollBar()->isVisible());
    QVERIFY(!stats->horizontalScrollBar()->isVisible());
    w.grab().save(out_dir() + "/gui_window_safety15.png");
    // A new scene brings its own safety distance back.
    QVERIFY(w.openScene(default_scene_path()));
    QCOMPARE(w.planningOptions().safety_distance, w.scene()->options.safety_distance);
  }

  void unavailablePlannerIsReportedNotFaked() {
    auto real = make_planning_backend();
    if (real->available()) QSKIP("this build links a planner");
    const std::string reason = real->unavailable_reason();
    MainWindow w(std::move(real));
    w.show();
    QVERIFY(w.openScene(default_scene_path()));
    QVERIFY(w.addGoal({"red_box", "table2_p1"}));
    w.startPlanning();
    QVERIFY(!w.planning());
    QCOMPARE(w.lastError(), QString::fromStdString(reason));
    QVERIFY(!w.planPanel()->plan());
    QVERIFY(w.findChild<QWidget*>("errorBox"));
  }

  void cancelStopsPlanningQuickly() {
    MainWindow w(std::make_unique<ScriptedBackend>(60000));
    w.show();
    QVERIFY(w.openScene(default_scene_path()));
    QVERIFY(w.addGoal({"blue_box", "table3_p1"}));
    QSignalSpy finished(&w, &MainWindow::planningFinished);
    w.startPlanning();
    QVERIFY(w.planning());
    QTest::qWait(100);
    QElapsedTimer timer;
    timer.start();
    QTest::mouseClick(w.goalPanel()->cancelButton(), Qt::LeftButton);
    QVERIFY(finished.wait(kCancelGuiBoundMs));
    // The planner thread stopped within the bound; the GUI saw it once its loop got there
    // (software GL frames on a loaded machine can take a while, hence the looser GUI bound).
    const double latency = w.planWorker()->lastCancelLatencyMs();
    QVERIFY2(latency >= 0 && latency < kCancelBoundMs, qPrintable(QString::number(latency)));
    qInfo("cancel: planner stopped after %.1f ms, GUI notified after %lld ms", latency,
          static_cast<long long>(timer.elapsed()));
    QCOMPARE(finished.first().first().value<PlanningStatus>(), PlanningStatus::Cancelled);
    QVERIFY(!w.planning());
    QVERIFY(w.goalPanel()->planButton()->isEnabled());
  }

  void cancelStopsTheRealPlannerWithin200ms() {
    auto real = make_planning_backend();
    if (!real->available()) QSKIP("this build links no planner");
    MainWindow w(std::move(real));
    w.show();
    QVERIFY(w.openScene(default_scene_path()));
    // Several goals keep the search busy long enough to cancel it mid-way.
    QVERIFY(w.addGoal({"red_box", "table2_p1"}));
    QVERIFY(w.addGoal({"blue_box", "table3_p1"}));
    QVERIFY(w.addGoal({"green_box", "table2_p2"}));
    // Three goals plan in ~0.5 s now, about when the first 'expanded' report arrives, so the
    // plan often came first (3 of 6 runs, 2026-12-17); five take ~1.4 s (CLI: 16 steps).
    QVERIFY(w.addGoal({"yellow_box", "table3_p2"}));
    QVERIFY(w.addGoal({"bottle1", "table2_p3"}));
    QSignalSpy finished(&w, &MainWindow::planningFinished);
    w.startPlanning();
    QVERIFY(w.planning());
    // Cancel at the planner's first progress report, not after a fixed wait: the three goals
    // take well under a second now, so a 1.5 s wait found the plan already made. Cancelled
    // there, the search waited for its next progress report (0.25 s) before it saw the flag:
    // 237-257 ms in 4 of 9 runs, until the module stopper forwarded it (2026-12-17).
    QTRY_VERIFY_WITH_TIMEOUT(
        !w.planning() || w.goalPanel()->progressLabel()->text().contains("expanded"),
        kRealPlannerRunMs);
    if (!w.planning()) QSKIP("the planner finished before it could be cancelled");
    const QString cancelled_during = w.goalPanel()->progressLabel()->text();
    w.cancelPlanning();
    QVERIFY(finished.wait(kCancelGuiBoundMs));
    // The search can return its plan between the progress report and cancel() (seen once in a
    // fresh-clone run at load 3: 'latency' -1, no cancelled run): a plan, not a late cancel.
    if (finished.first().first().value<PlanningStatus>() != PlanningStatus::Cancelled) {
      QVERIFY(w.lastResult() && w.lastResult()->status == PlanningStatus::Solved);
      QSKIP("the planner returned its plan before the cancel reached it");
    }
    const double latency = w.planWorker()->lastCancelLatencyMs();
    qInfo("real planner cancelled after %.1f ms (at '%s')", latency, qPrintable(cancelled_during));
    QVERIFY(latency >= 0);
    // The bound. The module library's cancel flag now stops motion queries too
    // (measured 39 ms); on a machine at load 20 it was 1.3-2.9 s, so a failure here under heavy
    // load says the planner polls its flag too rarely somewhere.
    QVERIFY2(latency < kCancelBoundMs, qPrintable(QString::number(latency)));
    QVERIFY(!w.planning());
  }

  void badSceneKeepsTheCurrentOne() {
    MainWindow w(make_planning_backend());
    w.show();
    QVERIFY(w.openScene(default_scene_path()));
    const auto scene = w.scene();
    QTemporaryDir tmp;
    QFile broken(tmp.filePath("broken.yaml"));
    QVERIFY(broken.open(QIODevice::WriteOnly));
    broken.write("name: broken\nrobot: [unclosed\n");
    broken.close();
    QVERIFY(!w.openScene(broken.fileName()));
    QVERIFY(w.lastError().contains("broken.yaml"));
    QCOMPARE(w.scene(), scene);
    QVERIFY(!w.openScene(tmp.filePath("missing.yaml")));
    QCOMPARE(w.scene(), scene);
  }

  /// A screenshot export failing half-way (a 4 KB file size limit, as a full disk) leaves the
  /// old file as it was and no partial or temporary file (docs/robustness.md).
  void failedScreenshotExportLeavesTheOldFile() {
    constexpr rlim_t kLimitBytes = 4096;
    MainWindow w(make_planning_backend());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openScene(default_scene_path()));
    QTemporaryDir tmp;
    const QString path = tmp.filePath("view.png");
    QVERIFY(w.exportScreenshot(path));
    QVERIFY2(QFileInfo(path).size() > qint64(kLimitBytes), "the view's PNG exceeds the limit");
    const QByteArray previous("previous screenshot\n");
    {
      QFile f(path);
      QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
      f.write(previous);
    }
    bool saved_ok = false;
    {
      const attache::test::FileSizeLimit limit(kLimitBytes);
      QVERIFY(limit.active());
      saved_ok = w.exportScreenshot(path);
    }
    QVERIFY(!saved_ok);
    QVERIFY(w.lastError().contains("view.png"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), previous);
    QCOMPARE(QDir(tmp.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot).size(),
             1);
  }

  void jointSlidersDriveDistancesAndTheSafetyColour() {
    MainWindow w(make_planning_backend());
    w.show();
    QVERIFY(QTest::qWaitForWindowExposed(&w));
    QVERIFY(w.openScene(default_scene_path()));
    QSignalSpy distances(&w, &MainWindow::distancesUpdated);
    QVERIFY(distances.wait(10000));
    QVERIFY(std::isfinite(w.minDistance()));
    const std::vector<DistanceSegment> before = w.sceneView()->content().distances;
    QVERIFY(!before.empty());
    QSlider* shoulder = w.jointPanel()->slider(1);
    shoulder->setValue(shoulder->value() + (shoulder->maximum() - shoulder->value()) / 2);
    QVERIFY(std::abs(w.worldState().q[1] - w.scene()->q_initial[1]) > 0.1);
    // The lines of the moved links follow the arm.
    auto moved = [&] {
      for (const auto& a : before)
        for (const auto& b : w.sceneView()->content().distances)
          if (a.a == b.a && std::abs(a.distance - b.distance) > 0.005) return true;
      return false;
    };
    QTRY_VERIFY_WITH_TIMEOUT(moved(), 10000);
    PlanningOptions o = w.planningOptions();
    o.safety_distance = w.minDistance() + 0.05;
    w.setPlanningOptions(o);
    QVERIFY(w.minDistanceLabel()->property("unsafe").toBool());
    QVERIFY(w.minDistanceLabel()->styleSheet().contains("#c62828"));
    w.grab().save(out_dir() + "/gui_window_unsafe.png");
  }
};

int main(int argc, char** argv) {
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  QSurfaceFormat::setDefaultFormat(format);
  QApplication app(argc, argv);
  qRegisterMetaType<PlanningStatus>("attache::ui::PlanningStatus");
  GuiTest test;
  const int failures = QTest::qExec(&test, argc, argv);
#if defined(ATTACHE_SANITIZED)
  keep_gl_driver_loaded();  // see ui/qt/gl_driver_pin.h
#endif
  return failures;
}

#include "test_gui.moc"
