// Saving in a real window (xvfb-run): the scene file's comments are kept, and undoing every
// edit gives back the same bytes.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/MainWindow.h"

#include <QApplication>
#include <QtTest>

using namespace kage::studio::test;

class SceneCommentsTest : public StudioFixture {
    Q_OBJECT

public:
    SceneCommentsTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void savingKeepsTheSceneFilesComments() {
        QByteArray commented = m_original;
        commented.replace("<scene ", "<!-- Village: the first level -->\n<scene ");
        commented.replace("        <entity name=\"House\"",
                          "        <!-- the only house -->\n        <entity name=\"House\"");
        QVERIFY(writeAll(m_sceneFile, commented));
        QString error;
        QVERIFY(document().openScene("SilenceOfNight/scenes/Village.kscene",
                                     &error)); // reload from disk
        QVERIFY(document().setProperty("House", "Transform", "position", "1 2 3"));
        QVERIFY(m_window->save());
        QByteArray saved = readAll(m_sceneFile);
        QVERIFY(saved.contains("<!-- Village: the first level -->\n<scene "));
        QVERIFY(saved.contains("        <!-- the only house -->\n        <entity name=\"House\""));
        undoAll();
        QVERIFY(m_window->save());
        QCOMPARE(readAll(m_sceneFile), commented); // unchanged: byte for byte, comments included
        QVERIFY(writeAll(m_sceneFile, m_original));
        QVERIFY(document().openScene("SilenceOfNight/scenes/Village.kscene", &error));
    }
};

KAGE_STUDIO_TEST_MAIN(SceneCommentsTest)
#include "SceneCommentsTest.moc"
