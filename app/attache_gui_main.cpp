// attache: the operator application. Opens the scene given on the command line, or the bundled
// default scene (scenes/tables.yaml).
//
// Exit codes are the README's table (core/error.h): 64 for bad flags, 65/66 for a scene that
// cannot be opened in --screenshot mode, 73 for a screenshot that cannot be saved. Interactively
// a broken scene is reported in the window and the application stays open.

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>
#include <cstdio>

#include "core/error.h"
#include "ui/planning_backend.h"
#include "ui/qt/gl_driver_pin.h"
#include "ui/qt/main_window.h"

namespace {

int code(attache::ExitCode c) {
  return static_cast<int>(c);
}

/// Prints "attache: <message>" and the usage line; the caller exits with 64.
int usage_error(const QCommandLineParser& cli, const QString& message) {
  std::fprintf(stderr, "attache: %s\n%s", qPrintable(message), qPrintable(cli.helpText()));
  return code(attache::ExitCode::Usage);
}

}  // namespace

int main(int argc, char** argv) {
  // The renderer needs an OpenGL 3.3 core context; ask for it before any widget exists.
  QSurfaceFormat format;
  format.setVersion(3, 3);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setDepthBufferSize(24);
  format.setSamples(4);
  QSurfaceFormat::setDefaultFormat(format);

  QApplication app(argc, argv);
  QApplication::setOrganizationName("Attache");
  QApplication::setApplicationName("attache");
  QApplication::setApplicationVersion("0.1.0");

  QCommandLineParser cli;
  cli.setApplicationDescription(
      "Attaché operator application: pick goals, plan, preview the plan.");
  const QCommandLineOption help = cli.addHelpOption();
  const QCommandLineOption version = cli.addVersionOption();
  cli.addPositionalArgument("scene", "Scene file to open (default: the bundled tables scene).",
                            "[scene]");
  const QCommandLineOption screenshot(
      "screenshot", "Save the view to <file> once the scene is shown, then quit.", "file");
  cli.addOption(screenshot);
  // parse() rather than process(): process() exits with 1 on a bad flag, outside our exit codes.
  if (!cli.parse(QCoreApplication::arguments())) return usage_error(cli, cli.errorText());
  if (cli.isSet(help)) cli.showHelp(code(attache::ExitCode::Success));
  if (cli.isSet(version)) cli.showVersion();
  if (cli.positionalArguments().size() > 1)
    return usage_error(cli, "expected at most one scene file");

  attache::ui::MainWindow window(attache::ui::make_planning_backend());
  window.show();
  const QString scene = cli.positionalArguments().isEmpty() ? attache::ui::default_scene_path()
                                                            : cli.positionalArguments().first();
  const bool scripted = cli.isSet(screenshot);
  // Open after the window is up so a slow or broken scene never leaves a blank screen. A
  // screenshot of a scene that did not open would be a silently wrong image, so that run ends.
  QTimer::singleShot(0, &window, [&window, scene, scripted] {
    if (window.openScene(scene) || !scripted) return;
    std::fprintf(stderr, "attache: %s\n", qPrintable(window.lastError()));
    // The loader's typed error decides, as in attache-cli: 66 for a missing scene, mesh or URDF.
    const int failed = window.lastSceneErrorCode();
    QApplication::exit(failed != 0 ? failed : code(attache::ExitCode::DataError));
  });
  if (scripted) {
    const QString path = cli.value(screenshot);
    constexpr int kSettleMs = 1500;  // first frames: mesh upload, distance lines
    QTimer::singleShot(kSettleMs, &window, [&window, path] {
      if (window.exportScreenshot(path)) {
        QApplication::exit(code(attache::ExitCode::Success));
        return;
      }
      std::fprintf(stderr, "attache: screenshot not saved: %s\n", qPrintable(window.lastError()));
      QApplication::exit(code(attache::ExitCode::CantCreate));
    });
  }
  const int status = app.exec();
#if defined(ATTACHE_SANITIZED)
  attache::ui::keep_gl_driver_loaded();  // LeakSanitizer's exit check, see gl_driver_pin.h
#endif
  return status;
}
