// The LOD panel in a real window (xvfb-run): levels generated in the background, cancelled
// between and inside levels, applied as one undo step without overwriting authored files.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/LodPanel.h"
#include "editor/ui/MainWindow.h"

#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <QApplication>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QtTest>

using namespace kage::studio::test;

class LodPanelTest : public StudioFixture {
    Q_OBJECT

public:
    LodPanelTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void lodGenerationRunsInTheBackgroundAndCancels() {
        // A dense mesh, so that a level takes long enough to cancel between levels.
        kage::geometry::Mesh sphere = kage::geometry::makeSphere(1.0f, 320, 160);
        QVERIFY(sphere.triangleCount() > 90000);
        QString meshFile = m_tree.path() + "/packages/SilenceOfNight/meshes/dense.obj";
        QVERIFY(writeAll(meshFile, QByteArray::fromStdString(kage::geometry::writeObj(sphere))));
        QVERIFY(document().setProperty("House", "Mesh", "mesh", "SilenceOfNight/meshes/dense.obj"));
        document().setSelection({"House"});
        m_window->findChild<QDockWidget*>("lodDock")->raise(); // a hidden panel reads no meshes
        auto* lod = m_window->lodPanel();
        QTRY_VERIFY(lod->isVisible());
        QCOMPARE(lod->shownEntity(), QString("House"));
        QSignalSpy finished(lod, &kage::studio::ui::LodPanel::generationFinished);
        QVERIFY(lod->generate());
        QVERIFY(lod->isRunning());
        QVERIFY(lod->cancelButton()->isEnabled());
        QTest::mouseClick(lod->cancelButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        QVERIFY(lod->lastRunCancelled());
        QVERIFY(lod->generated().size() < 3);
        QVERIFY(!lod->isRunning());
        // Cancel stops the level being decimated: once the first level has begun (the bar
        // moved, fed from the job), nothing at all comes out.
        lod->ratio(1)->setValue(0.01);
        QVERIFY(lod->generate());
        QTRY_VERIFY_WITH_TIMEOUT(lod->progress()->value() > 0, 60000);
        QVERIFY(lod->progress()->value() < lod->progress()->maximum() / 3);
        lod->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 2, 60000);
        QVERIFY(lod->lastRunCancelled());
        QCOMPARE(lod->generated().size(), std::size_t(0));
        // An authored file of the name Apply would use is never overwritten.
        QString authored = m_tree.path() + "/packages/SilenceOfNight/meshes/dense_lod2.obj";
        QVERIFY(writeAll(authored, "# authored by hand\n"));
        // A full run: three levels, fewer triangles each, an error estimate, then applied as one
        // step.
        lod->ratio(1)->setValue(0.2);
        lod->ratio(2)->setValue(0.05);
        lod->ratio(3)->setValue(0.01);
        QTest::mouseClick(lod->generateButton(), Qt::LeftButton);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 3, 120000);
        QVERIFY(!lod->lastRunCancelled());
        QCOMPARE(lod->generated().size(), std::size_t(3));
        QCOMPARE(lod->progress()->value(), lod->progress()->maximum());
        std::size_t previous = sphere.triangleCount();
        for (const kage::geometry::LodLevel& level : lod->generated()) {
            QVERIFY(level.mesh.triangleCount() < previous);
            QVERIFY(level.geometricError > 0.0f);
            previous = level.mesh.triangleCount();
        }
        QCOMPARE(lod->table()->rowCount(), 4);
        QVERIFY(lod->table()->item(1, 0)->text().contains("generated"));
        int steps = document().undoStack().index();
        QString error;
        QVERIFY2(lod->apply(&error), qPrintable(error));
        QCOMPARE(document().undoStack().index(), steps + 1);
        QCOMPARE(document().valueText("House", "Mesh", "lod1Mesh"),
                 QString("SilenceOfNight/meshes/dense_lod1.obj"));
        QCOMPARE(document().valueText("House", "Mesh", "lod2Mesh"),
                 QString("SilenceOfNight/meshes/dense_lod2_2.obj"));
        QCOMPARE(readAll(authored), QByteArray("# authored by hand\n"));
        QVERIFY(
            QFileInfo::exists(m_tree.path() + "/packages/SilenceOfNight/meshes/dense_lod3.obj"));
        // The applied levels are now authored ones, read in the background with their counts.
        QTRY_VERIFY_WITH_TIMEOUT(
            lod->table()->item(1, 0)->text().contains("authored") &&
                lod->table()->item(1, 2)->text() ==
                    QString::number(lod->generated()[0].mesh.triangleCount()) &&
                lod->table()->item(3, 2)->text() ==
                    QString::number(lod->generated()[2].mesh.triangleCount()),
            60000);
        QCOMPARE(lod->table()->item(0, 2)->text(), QString::number(sphere.triangleCount()));
        QVERIFY(!lod->table()->item(3, 3)->text().isEmpty()); // its error against the full mesh
        double d1 = document().valueText("House", "Mesh", "lod1Distance").toDouble();
        double d3 = document().valueText("House", "Mesh", "lod3Distance").toDouble();
        QVERIFY(d1 > 0 && d3 > d1);
        // Applied after a cancelled run, the levels it did not make go in the same step: with
        // lod1..lod3 at 20/40/60 m and only a new lod1, the old lod2 and lod3 are not drawn after
        // it (the game would mix old and new meshes, the old ones nearer than the new one).
        QString oldLod1 = document().valueText("House", "Mesh", "lod1Mesh");
        for (int level = 1; level <= 3; ++level)
            QVERIFY(document().setProperty("House", "Mesh", QString("lod%1Distance").arg(level),
                                           QString::number(20 * level)));
        lod->ratio(1)->setValue(0.5);
        lod->ratio(2)->setValue(0.01);
        lod->ratio(3)->setValue(0.01);
        QVERIFY(lod->generate());
        // The first level done, the second (the slow one) begun: cancel.
        QTRY_VERIFY_WITH_TIMEOUT(lod->progress()->value() > lod->progress()->maximum() / 3, 60000);
        lod->cancel();
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 4, 60000);
        QVERIFY(lod->lastRunCancelled());
        const std::size_t made = lod->generated().size();
        QVERIFY2(made >= 1 && made < 3, qPrintable(QString::number(made)));
        steps = document().undoStack().index();
        QVERIFY2(lod->apply(&error), qPrintable(error));
        QCOMPARE(document().undoStack().index(), steps + 1);
        QVERIFY(document().valueText("House", "Mesh", "lod1Mesh") != oldLod1);
        for (std::size_t level = made + 1; level <= 3; ++level)
            QVERIFY2(
                document().valueText("House", "Mesh", QString("lod%1Mesh").arg(level)).isEmpty(),
                qPrintable(QString("lod%1Mesh is still set").arg(level)));
        double previousDistance = 0;
        for (std::size_t level = 1; level <= made; ++level) {
            double d = document()
                           .valueText("House", "Mesh", QString("lod%1Distance").arg(level))
                           .toDouble();
            QVERIFY(d > previousDistance);
            previousDistance = d;
        }
        // Undone, the authored levels are back as they were.
        document().undoStack().undo();
        QCOMPARE(document().valueText("House", "Mesh", "lod1Mesh"), oldLod1);
        QCOMPARE(document().valueText("House", "Mesh", "lod3Distance"), QString("60"));
        undoAll();
        // Opening the project again: an entity of the same name is read afresh (here its mesh
        // file changed on disk meanwhile).
        QVERIFY(document().setProperty("House", "Mesh", "mesh", "SilenceOfNight/meshes/dense.obj"));
        QVERIFY(m_window->save());
        kage::geometry::Mesh smaller = kage::geometry::makeSphere(1.0f, 32, 16);
        QVERIFY(writeAll(meshFile, QByteArray::fromStdString(kage::geometry::writeObj(smaller))));
        QString error2;
        QVERIFY2(m_window->openProject(m_project, &error2), qPrintable(error2));
        document().setSelection({"House"});
        QCOMPARE(lod->shownEntity(), QString("House"));
        QTRY_COMPARE_WITH_TIMEOUT(lod->table()->item(0, 2)->text(),
                                  QString::number(smaller.triangleCount()), 60000);
        QVERIFY(!lod->applyButton()->isEnabled());
        QVERIFY(document().resetProperty("House", "Mesh", "mesh")); // saved with the override
        QVERIFY(m_window->save());
        QCOMPARE(readAll(m_sceneFile), m_original);
    }
};

KAGE_STUDIO_TEST_MAIN(LodPanelTest)
#include "LodPanelTest.moc"
