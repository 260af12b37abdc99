// The viewport's share of a 10,000-entity scene (bin/bench/studio_viewport_bench): building the
// view when the document opens, one frame, a selection change and one edit, each until the frame
// is drawn. The same scene mix as studio_bench (houses, guards with perception overlays, chairs,
// lights, pickups on a 4 m grid). Prints medians; KAGE_BENCH_SMOKE=1 runs it small (CTest).
// Pin it (taskset -c 0): the machine is shared.
#include "editor/model/Document.h"
#include "editor/viewport/SceneViewport.h"
#include "tests/editor/StudioFixture.h"

#include "runtime/engine/Engine.h"
#include "runtime/io/Schema.h"

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using kage::studio::test::copyTree;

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

double ms(QElapsedTimer& clock) {
    return double(clock.nsecsElapsed()) / 1e6;
}

} // namespace

int main(int argc, char** argv) {
    kage::studio::viewport::SceneViewport::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    bool smoke = qEnvironmentVariableIntValue("KAGE_BENCH_SMOKE") != 0;
    int entities = argc > 1 ? std::atoi(argv[1]) : (smoke ? 500 : 10000);
    int repetitions = smoke ? 1 : 3, frames = smoke ? 3 : 15;

    QTemporaryDir tree;
    QString root = QString::fromStdString(kage::io::dataRoot());
    if (!tree.isValid() || !copyTree(root + "/projects", tree.path() + "/projects") ||
        !copyTree(root + "/packages", tree.path() + "/packages")) {
        std::fprintf(stderr, "studio_viewport_bench: cannot copy the demo project\n");
        return 1;
    }
    QFile scene(tree.path() + "/packages/SilenceOfNight/scenes/Bench.kscene");
    if (!scene.open(QIODevice::WriteOnly) || scene.write(benchScene(entities)) < 0) return 1;
    scene.close();

    kage::studio::model::Document document(kage::engine::registerBuiltinModules);
    kage::studio::viewport::SceneViewport view(document);
    view.setFixedSize(1280, 720);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) return 1;

    std::vector<double> open, first, frame, bare, select, edit;
    for (int rep = 0; rep < repetitions; ++rep) {
        QElapsedTimer clock;
        clock.start();
        QString error;
        if (!document.openProject(tree.path() + "/projects/SilenceOfNight",
                                  "SilenceOfNight/scenes/Bench.kscene", &error)) {
            std::fprintf(stderr, "studio_viewport_bench: %s\n", qPrintable(error));
            return 1;
        }
        open.push_back(ms(clock));
        view.renderNow();
        first.push_back(ms(clock));
        for (int f = 0; f < frames; ++f) {
            view.setCamera(QVector3D(40.0f + f, 120, 160), QVector3D(0, 0, 0));
            clock.restart();
            view.renderNow();
            frame.push_back(ms(clock));
        }
        view.setPerceptionOverlays(false);
        for (int f = 0; f < frames; ++f) {
            view.setCamera(QVector3D(40.0f + f, 120, 160), QVector3D(0, 0, 0));
            clock.restart();
            view.renderNow();
            bare.push_back(ms(clock));
        }
        view.setPerceptionOverlays(true);
        for (int f = 0; f < frames; ++f) {
            QString name = QStringLiteral("Guard%1").arg(1 + 10 * f);
            if (!document.contains(name)) continue;
            clock.restart();
            document.setSelection({name});
            view.renderNow();
            select.push_back(ms(clock));
            clock.restart();
            document.setProperty(name, "Transform", "position", QStringLiteral("%1 0 1").arg(f));
            view.renderNow();
            edit.push_back(ms(clock));
        }
    }
    std::printf("studio_viewport_bench: %d entities (%d mesh actors, %d VTK props), 1280x720, %d "
                "repetitions\n",
                entities, view.meshActorCount(), view.propCount(), repetitions);
    std::printf("  open: document + view built        median %9.1f ms\n", median(open));
    std::printf("  open until the first frame          median %9.1f ms\n", median(first));
    std::printf("  one frame (camera moved)            median %9.1f ms\n", median(frame));
    std::printf("  one frame without perception overlays median %7.1f ms\n", median(bare));
    std::printf("  select a guard -> frame             median %9.1f ms\n", median(select));
    std::printf("  move a guard (one undo step) -> frame median %7.1f ms\n", median(edit));
    return 0;
}
