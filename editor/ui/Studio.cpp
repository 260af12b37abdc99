#include "editor/ui/Studio.h"

#include "editor/model/Text.h"
#include "editor/ui/MainWindow.h"
#include "editor/viewport/SceneViewport.h"

#include "runtime/io/Schema.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QThread>
#include <QWindow>

#include <cstdio>

namespace kage::studio::ui {

namespace {

/** Waits (events flowing) until the window is on screen and its 3D view has drawn a frame. */
bool waitUntilRendered(QApplication& app, MainWindow& window) {
    QElapsedTimer clock;
    clock.start();
    auto ready = [&] {
        bool exposed = window.windowHandle() && window.windowHandle()->isExposed();
        return exposed && window.sceneViewport()->hasRendered();
    };
    while (!ready()) {
        if (clock.elapsed() > 30000) return false;
        app.processEvents(QEventLoop::AllEvents, 20);
        QThread::msleep(5);
    }
    // A few more rounds so docks, toolbars and the last frame have painted.
    for (int i = 0; i < 20; ++i) {
        app.processEvents(QEventLoop::AllEvents, 10);
        QThread::msleep(5);
    }
    return true;
}

} // namespace

int runStudio(QApplication& app) {
    QApplication::setOrganizationName("Kage");
    QApplication::setApplicationName("Kage Studio");
    QCommandLineParser parser;
    parser.setApplicationDescription("Kage Studio: the level and behaviour editor.");
    parser.addHelpOption();
    parser.addPositionalArgument(
        "PROJECT", "A .kproject file or its folder (default: the bundled demo).", "[PROJECT]");
    QCommandLineOption screenshot(
        "screenshot", "Write the window as a PNG once it has rendered, then exit.", "FILE");
    parser.addOption(screenshot);
    if (!parser.parse(app.arguments())) {
        std::fprintf(stderr, "kage-studio: %s\n%s", qPrintable(parser.errorText()),
                     qPrintable(parser.helpText()));
        return 2;
    }
    if (parser.isSet("help")) {
        std::printf("%s", qPrintable(parser.helpText()));
        return 0;
    }
    if (parser.positionalArguments().size() > 1) {
        std::fprintf(stderr, "kage-studio: one PROJECT at most\n%s", qPrintable(parser.helpText()));
        return 2;
    }
    QString project = parser.positionalArguments().value(
        0, toQt(io::dataRoot()) + QStringLiteral("/projects/SilenceOfNight"));

    // A screenshot run neither asks about nor touches a recovery file the user may have.
    if (parser.isSet(screenshot) && qEnvironmentVariableIsEmpty("KAGE_STUDIO_RECOVERY"))
        qputenv("KAGE_STUDIO_RECOVERY", "ignore");
    MainWindow window;
    QString error;
    if (!window.openProject(project, &error)) {
        std::fprintf(stderr, "kage-studio: %s\n", qPrintable(error));
        return 1;
    }
    window.show();
    if (!parser.isSet(screenshot)) return app.exec();

    if (!waitUntilRendered(app, window)) {
        std::fprintf(stderr, "kage-studio: the window was not shown and rendered within 30 s\n");
        return 1;
    }
    QString file = parser.value(screenshot);
    if (!window.screenshot().save(file, "PNG")) {
        std::fprintf(stderr, "kage-studio: cannot write %s\n", qPrintable(file));
        return 1;
    }
    return 0;
}

} // namespace kage::studio::ui
