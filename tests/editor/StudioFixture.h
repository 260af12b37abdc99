#pragma once

#include "editor/model/Document.h"
#include "editor/ui/MainWindow.h"

#include <QByteArray>
#include <QMessageBox>
#include <QObject>
#include <QString>
#include <QTemporaryDir>

#include <memory>

class QDoubleSpinBox;

namespace kage::studio::ui {
class PropertyEditor;
}

namespace kage::studio::test {

/** Copies every file under `from` to the same place under `to`. */
bool copyTree(const QString& from, const QString& to);
QByteArray readAll(const QString& path);
bool writeAll(const QString& path, const QByteArray& bytes);
/** Clicks `button` of the next modal message box, shortly after the call that opens it. */
void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr);
/** Undoes every step on the document's stack. */
void undoAllOf(model::Document& document);
/** The `index`th spin box of a property editor (a vector's X, Y, Z), or null. */
QDoubleSpinBox* spinOf(ui::PropertyEditor* editor, int index = 0);
/** Before the QApplication: the surface format the viewport's GL view needs. */
void prepareApplication();

/**
 * The studio as its window tests use it, set up once per test executable: the test's own
 * config and state folders (CTest gives each test its own XDG_CONFIG_HOME and XDG_STATE_HOME;
 * they are verified and emptied, never the user's), a copy of projects/ and packages/ in a
 * temporary folder (saving never touches the source tree), and a MainWindow with the demo
 * project open, shown and exposed. After each test the undo stack is undone and the selection
 * cleared; at the end the window closes without the unsaved-changes question.
 *
 * A test class derives from it and adds its test functions as private slots; QtTest runs the
 * fixture's initTestCase, cleanup and cleanupTestCase (a test class that needs more defines its
 * own and calls these first):
 * \code
 * class RenameTest : public kage::studio::test::StudioFixture {
 *     Q_OBJECT
 * public:
 *     RenameTest() : StudioFixture("KageStudioPanelTest") {}
 * private Q_SLOTS:
 *     void renameUpdatesReferencesInOneStep() { QVERIFY(document().renameEntity("Guard1", "S")); }
 * };
 * KAGE_STUDIO_TEST_MAIN(RenameTest)
 * \endcode
 */
class StudioFixture : public QObject {
    Q_OBJECT
public:
    /** `organization` names the QSettings file inside the test's own config folder. */
    explicit StudioFixture(QString organization);
    ~StudioFixture() override;

protected Q_SLOTS:
    void initTestCase();
    void cleanup();
    void cleanupTestCase();

protected:
    model::Document& document() { return m_window->document(); }
    void undoAll() { undoAllOf(document()); }
    /** Undoes everything, saves, and expects the scene file's original bytes. */
    void saveAndCompareWithOriginal();
    /** Opens the test project in `window`, its recovery question answered by `answer`
     *  (accept, decline or ignore). */
    bool openAnsweringRecovery(ui::MainWindow& window, const char* answer, QString* error);

    QTemporaryDir m_tree; // a copy of projects/ and packages/
    QString m_project;    // the demo project in it
    QString m_sceneFile;  // its scene, and the scene's bytes before any test
    QByteArray m_original;
    std::unique_ptr<ui::MainWindow> m_window;

private:
    QString m_organization;
};

} // namespace kage::studio::test

/** main() of a studio window test: the viewport's surface format, the application, the test. */
#define KAGE_STUDIO_TEST_MAIN(TestClass)                                                           \
    int main(int argc, char** argv) {                                                              \
        kage::studio::test::prepareApplication();                                                  \
        QApplication app(argc, argv);                                                              \
        TestClass test;                                                                            \
        return QTest::qExec(&test, argc, argv);                                                    \
    }
