// attache: the operator application. Opens the scene given on the command line, or the bundled
// default scene (scenes/tables.yaml).

#include <QApplication>
#include <QCommandLineParser>
#include <QSurfaceFormat>
#include <QTimer>

#include "ui/planning_backend.h"
#include "ui/qt/main_window.h"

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
  cli.addHelpOption();
  cli.addVersionOption();
  cli.addPositionalArgument("scene", "Scene file to open (default: the bundled tables scene).",
                            "[scene]");
  QCommandLineOption screenshot(
      "screenshot", "Save the view to <file> once the scene is shown, then quit.", "file");
  cli.addOption(screenshot);
  cli.process(app);

  attache::ui::MainWindow window(attache::ui::make_planning_backend());
  window.show();
  const QString scene = cli.positionalArguments().isEmpty() ? attache::ui::default_scene_path()
                                                            : cli.positionalArguments().first();
  // Open after the window is up so a slow or broken scene never leaves a blank screen.
  QTimer::singleShot(0, &window, [&window, scene] { window.openScene(scene); });
  if (cli.isSet(screenshot)) {
    const QString path = cli.value(screenshot);
    constexpr int kSettleMs = 1500;  // first frames: mesh upload, distance lines
    QTimer::singleShot(kSettleMs, &window, [&window, path] {
      QApplication::exit(window.exportScreenshot(path) ? 0 : 1);
    });
  }
  return app.exec();
}
