#include "tests/editor/StudioFixture.h"
#include "tests/editor/TestFolders.h"

#include "editor/model/Autosave.h"
#include "editor/model/Text.h"
#include "editor/ui/PropertyEditors.h"
#include "editor/viewport/SceneViewport.h"

#include "runtime/io/Schema.h"

#include <QApplication>
#include <QDir>
#include <QDirIterator>
#include <QDoubleSpinBox>
#include <QFile>
#include <QPushButton>
#include <QSettings>
#include <QTimer>
#include <QtTest>

namespace kage::studio::test {

bool copyTree(const QString& from, const QString& to) {
    QDirIterator it(from, QDir::Files | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        QString file = it.next();
        QString target = to + file.mid(from.size());
        QDir().mkpath(QFileInfo(target).absolutePath());
        if (!QFile::copy(file, target)) return false;
    }
    return true;
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeAll(const QString& path, const QByteArray& bytes) {
    QFile file(path);
    return file.open(QIODevice::WriteOnly | QIODevice::Truncate) &&
           file.write(bytes) == bytes.size();
}

void answerNextMessageBox(QMessageBox::StandardButton button, QString* text) {
    QTimer::singleShot(300, [button, text] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            if (text) *text = box->text();
            box->button(button)->click();
        }
    });
}

void undoAllOf(model::Document& document) {
    while (document.undoStack().canUndo())
        document.undoStack().undo();
}

QDoubleSpinBox* spinOf(ui::PropertyEditor* editor, int index) {
    if (!editor) return nullptr;
    auto spins = editor->findChildren<QDoubleSpinBox*>();
    return index < spins.size() ? spins[index] : nullptr;
}

void prepareApplication() {
    viewport::SceneViewport::setDefaultSurfaceFormat();
}

StudioFixture::StudioFixture(QString organization) : m_organization(std::move(organization)) {}

StudioFixture::~StudioFixture() = default;

void StudioFixture::initTestCase() {
    QCoreApplication::setOrganizationName(m_organization);
    QVERIFY(m_tree.isValid());
    // Clearing the settings and the state folder below must never clear the user's own.
    verifyOwnConfigAndState();
    if (QTest::currentTestFailed()) return;
    QSettings().clear();
    QDir(model::Autosave::stateDirectory()).removeRecursively();
    QString root = toQt(io::dataRoot());
    QVERIFY(copyTree(root + "/projects", m_tree.path() + "/projects"));
    QVERIFY(copyTree(root + "/packages", m_tree.path() + "/packages"));
    m_project = m_tree.path() + "/projects/SilenceOfNight";
    m_sceneFile = m_tree.path() + "/packages/SilenceOfNight/scenes/Village.kscene";
    m_original = readAll(m_sceneFile);
    QVERIFY(!m_original.isEmpty());
    m_window = std::make_unique<ui::MainWindow>();
    QString error;
    QVERIFY2(m_window->openProject(m_project, &error), qPrintable(error));
    m_window->resize(1400, 860);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
}

void StudioFixture::cleanup() {
    if (m_window) {
        undoAll();
        document().setSelection({});
    }
}

void StudioFixture::cleanupTestCase() {
    if (!m_window) return;
    undoAll();
    document().undoStack().setClean(); // close without the unsaved-changes question
    m_window->close();
    m_window.reset();
}

void StudioFixture::saveAndCompareWithOriginal() {
    undoAll();
    QVERIFY(m_window->save());
    QCOMPARE(readAll(m_sceneFile), m_original);
}

bool StudioFixture::openAnsweringRecovery(ui::MainWindow& window, const char* answer,
                                          QString* error) {
    qputenv("KAGE_STUDIO_RECOVERY", answer);
    bool opened = window.openProject(m_project, error);
    qunsetenv("KAGE_STUDIO_RECOVERY");
    return opened;
}

} // namespace kage::studio::test
