// Kage Studio on a 10,000-entity scene: time to interactive (window shown, first viewport frame)
// and selecting an entity until the inspector is rebuilt for it. Prints medians; goals: ≤ 2 s and
// ≤ 50 ms. KAGE_BENCH_SMOKE=1 (the CTest run) uses 2,000 entities and one repetition.
//   xvfb-run -a taskset -c 0 bin/bench/studio_bench [ENTITIES] [REPETITIONS]
#include "editor/ui/Inspector.h"
#include "editor/ui/MainWindow.h"
#include "editor/viewport/SceneViewport.h"
#include "tests/editor/StudioFixture.h"

#include "runtime/io/Schema.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QSettings>
#include <QTemporaryDir>
#include <QThread>
#include <QWindow>

#include <algorithm>
#include <cstdio>
#include <random>
#include <vector>

using kage::studio::test::copyTree;

namespace {

/** A scene of `count` standard entities of five kinds on a 4 m grid, plus the demo's primary
 * entities. */
QByteArray benchScene(int count) {
    struct Kind {
        const char* name;
        const char* templateName;
        int share; // of 100
    };
    const Kind kinds[] = {{"House", "SilenceOfNight/House", 20},
                          {"Guard", "SilenceOfNight/Samurai", 30},
                          {"Chair", "Reference/Chair", 20},
                          {"Light", "Base/Light", 15},
                          {"Pickup", "Base/Pickup", 15}};
    QByteArray out =
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<scene name=\"Bench\">\n    <primary>\n"
        "        <entity name=\"priPhysics\" template=\"Base/PhysicsWorld\"/>\n"
        "        <entity name=\"priAI\" template=\"Base/AIManager\"/>\n    </primary>\n    "
        "<entities>\n";
    int side = int(std::ceil(std::sqrt(double(count))));
    for (int i = 0; i < count; ++i) {
        int pick = (i * 37) % 100, k = 0;
        for (int acc = kinds[0].share; pick >= acc; acc += kinds[++k].share) {
        }
        double x = (i % side - side / 2) * 4.0, z = (i / side - side / 2) * 4.0;
        out += QStringLiteral("        <entity name=\"%1%2\" template=\"%3\">\n"
                              "            <component name=\"Transform\">\n"
                              "                <property name=\"position\" value=\"%4 0 %5\"/>\n"
                              "            </component>\n        </entity>\n")
                   .arg(kinds[k].name)
                   .arg(i)
                   .arg(kinds[k].templateName)
                   .arg(x)
                   .arg(z)
                   .toUtf8();
    }
    out += "    </entities>\n</scene>\n";
    return out;
}

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

} // namespace

int main(int argc, char** argv) {
    kage::studio::viewport::SceneViewport::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName("KageStudioBench");
    qputenv("KAGE_STUDIO_RECOVERY", "ignore");
    bool smoke = qEnvironmentVariableIntValue("KAGE_BENCH_SMOKE") != 0;
    int entities = argc > 1 ? std::atoi(argv[1]) : (smoke ? 2000 : 10000);
    int repetitions = argc > 2 ? std::atoi(argv[2]) : (smoke ? 1 : 5);
    int selections = smoke ? 10 : 50;

    QTemporaryDir tree;
    QString root = QString::fromStdString(kage::io::dataRoot());
    if (!tree.isValid() || !copyTree(root + "/projects", tree.path() + "/projects") ||
        !copyTree(root + "/packages", tree.path() + "/packages")) {
        std::fprintf(stderr, "studio_bench: cannot copy the demo project\n");
        return 1;
    }
    QFile scene(tree.path() + "/packages/SilenceOfNight/scenes/Bench.kscene");
    QFile project(tree.path() + "/projects/SilenceOfNight/SilenceOfNight.kproject");
    if (!scene.open(QIODevice::WriteOnly) || scene.write(benchScene(entities)) < 0 ||
        !project.open(QIODevice::ReadWrite)) {
        std::fprintf(stderr, "studio_bench: cannot write the bench scene\n");
        return 1;
    }
    scene.close();
    QByteArray manifest = project.readAll().replace("SilenceOfNight/scenes/Village.kscene",
                                                    "SilenceOfNight/scenes/Bench.kscene");
    project.resize(0);
    project.write(manifest);
    project.close();

    std::vector<double> interactive, opened, selectMs, frameMs;
    double worstSelect = 0;
    for (int rep = 0; rep < repetitions; ++rep) {
        QElapsedTimer clock;
        clock.start();
        auto window = std::make_unique<kage::studio::ui::MainWindow>();
        QString error;
        if (!window->openProject(tree.path() + "/projects/SilenceOfNight", &error)) {
            std::fprintf(stderr, "studio_bench: %s\n", qPrintable(error));
            return 1;
        }
        opened.push_back(double(clock.nsecsElapsed()) / 1e6);
        window->resize(1400, 860);
        window->show();
        auto ready = [&] {
            bool exposed = window->windowHandle() && window->windowHandle()->isExposed();
            return exposed && window->sceneViewport()->hasRendered();
        };
        while (!ready()) {
            if (clock.elapsed() > 120000) {
                std::fprintf(stderr, "studio_bench: no first frame within 120 s\n");
                return 1;
            }
            app.processEvents(QEventLoop::AllEvents, 5);
        }
        interactive.push_back(double(clock.nsecsElapsed()) / 1e6);

        // Selecting: every panel following the selection updated and the rebuilt inspector laid
        // out (its posted layout requests); the viewport's next frame is timed apart, since it
        // is drawn from the event loop.
        std::mt19937 random(42 + unsigned(rep));
        std::vector<std::string> names = window->document().scene().entityNames();
        for (int i = 0; i < selections; ++i) {
            QString name = QString::fromStdString(names[random() % names.size()]);
            QElapsedTimer select;
            select.start();
            window->document().setSelection({name});
            QCoreApplication::sendPostedEvents(nullptr, QEvent::LayoutRequest);
            double ms = double(select.nsecsElapsed()) / 1e6;
            if (window->inspector()->shownEntity() != name) {
                std::fprintf(stderr, "studio_bench: the inspector does not show %s\n",
                             qPrintable(name));
                return 1;
            }
            selectMs.push_back(ms);
            worstSelect = std::max(worstSelect, ms);
            app.processEvents(); // the viewport's frame of the new selection
            frameMs.push_back(double(select.nsecsElapsed()) / 1e6);
        }
        window->document().undoStack().setClean();
        window->close();
        window.reset();
        app.processEvents();
    }
    double tti = median(interactive), sel = median(selectMs);
    std::printf("studio_bench: %d entities, %d repetitions, %d selections each\n", entities,
                repetitions, selections);
    std::printf("  document open (model + panels filled): median %8.1f ms\n", median(opened));
    std::printf("  time to interactive (first frame):     median %8.1f ms   goal <= 2000 ms  %s\n",
                tti, tti <= 2000 ? "ok" : "MISSED");
    std::printf("  select -> inspector refreshed:          median %8.2f ms   goal <= 50 ms    %s "
                "(worst %.2f ms)\n",
                sel, sel <= 50 ? "ok" : "MISSED", worstSelect);
    std::printf("  select -> events processed (viewport):  median %8.2f ms\n", median(frameMs));
    return 0;
}
