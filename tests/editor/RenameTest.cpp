// Renaming an entity in a real window (xvfb-run): the references to it follow, in one undo step.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/Inspector.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/PropertyEditors.h"

#include <QApplication>
#include <QtTest>

using namespace kage::studio::test;

class RenameTest : public StudioFixture {
    Q_OBJECT

public:
    RenameTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void renameUpdatesReferencesInOneStep() {
        QString camera = document().createEntity("Base/Camera");
        QVERIFY(!camera.isEmpty());
        QVERIFY(document().setProperty(camera, "Camera", "follow", "@Guard1.Transform"));
        // A reference picker is offered for the reference property.
        document().setSelection({camera});
        QVERIFY(m_window->inspector()->editor("Camera", "follow")->findChild<QObject*>("picker"));
        int steps = document().undoStack().index();
        QVERIFY(document().renameEntity("Guard1", "Sentry"));
        QCOMPARE(document().valueText(camera, "Camera", "follow"), QString("@Sentry.Transform"));
        QCOMPARE(document().undoStack().index(), steps + 1);
        QVERIFY(document().referencesTo("Guard1").isEmpty());
        document().undoStack().undo();
        QVERIFY(document().contains("Guard1"));
        QCOMPARE(document().valueText(camera, "Camera", "follow"), QString("@Guard1.Transform"));
        saveAndCompareWithOriginal();
    }
};

KAGE_STUDIO_TEST_MAIN(RenameTest)
#include "RenameTest.moc"
