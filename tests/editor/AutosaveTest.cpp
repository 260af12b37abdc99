// Autosave and recovery in real windows (xvfb-run): the recovery file after a simulated crash
// and after SIGKILL (a child process), edited templates with it, declining, ignoring and
// accepting it, an earlier version's recovery, and Save As.
#include "tests/editor/StudioFixture.h"

#include "editor/model/Autosave.h"
#include "editor/ui/MainWindow.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QMessageBox>
#include <QProcess>
#include <QtTest>

#include <csignal>

using kage::studio::ui::MainWindow;
using namespace kage::studio::test;

namespace {

QStringList recoveredTemplateNames(const kage::studio::model::Autosave& autosave) {
    QStringList names;
    if (auto kept = autosave.readRecovery())
        for (const auto& entry : kept->templates)
            names << entry.first;
    return names;
}

} // namespace

class AutosaveTest : public StudioFixture {
    Q_OBJECT

public:
    AutosaveTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void autosaveSurvivesACrashAndIsRecovered() {
        // A separate window plays the session that crashes.
        qputenv("KAGE_AUTOSAVE_INTERVAL_MS", "100");
        auto crashing = std::make_unique<MainWindow>();
        qunsetenv("KAGE_AUTOSAVE_INTERVAL_MS");
        QString error;
        QVERIFY2(crashing->openProject(m_project, &error), qPrintable(error));
        QCOMPARE(crashing->autosave().intervalMs(), 100);
        QString recovery = crashing->autosave().recoveryFile();
        QVERIFY(recovery.startsWith(kage::studio::model::Autosave::stateDirectory() + "/Village-"));
        QVERIFY(!QFileInfo::exists(recovery));
        QVERIFY(crashing->document().setProperty("Guard1", "Transform", "position", "7 0 7"));
        QTRY_VERIFY(QFileInfo::exists(recovery)); // the timer wrote it
        QVERIFY(readAll(recovery).contains("value=\"7 0 7\""));
        QCOMPARE(readAll(m_sceneFile), m_original); // never over the document itself
        // The crash: the window goes without closing, saving or asking.
        crashing.reset();
        QVERIFY(QFileInfo::exists(recovery));

        // The next start offers it; declining deletes it.
        qputenv("KAGE_STUDIO_RECOVERY", "decline");
        {
            MainWindow declined;
            QVERIFY(declined.openProject(m_project, &error));
            QVERIFY(!declined.document().isModified());
            QVERIFY(!QFileInfo::exists(recovery));
        }
        qunsetenv("KAGE_STUDIO_RECOVERY");
        QVERIFY(writeAll(
            recovery, readAll(m_sceneFile)
                          .replace("<entity name=\"Guard1\" template=\"SilenceOfNight/Samurai\">",
                                   "<entity name=\"Guard1\" template=\"SilenceOfNight/Samurai\">\n"
                                   "            <component name=\"Health\">\n"
                                   "                <property name=\"maxHealth\" value=\"77\"/>\n"
                                   "            </component>")));
        // Accepted in the dialog: the document holds the recovered edit, modified, undoable.
        MainWindow recovered;
        QString asked;
        answerNextMessageBox(QMessageBox::Yes, &asked);
        QVERIFY(recovered.openProject(m_project, &error));
        QVERIFY2(asked.contains("autosaved"), qPrintable(asked));
        QCOMPARE(recovered.document().valueText("Guard1", "Health", "maxHealth"), QString("77"));
        QVERIFY(recovered.document().isModified());
        QVERIFY(QFileInfo::exists(recovery)); // until saved
        QVERIFY(recovered.save());
        QVERIFY(!QFileInfo::exists(recovery));
        QVERIFY(readAll(m_sceneFile).contains("value=\"77\""));
        recovered.document().undoStack().undo();
        QVERIFY(recovered.save());
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void aProcessKilledWithSigkillLeavesARecoveryFile() {
        QString recovery = kage::studio::model::Autosave::recoveryFileFor(m_sceneFile);
        QFile::remove(recovery);
        QProcess child;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert("KAGE_AUTOSAVE_INTERVAL_MS", "100");
        environment.insert("KAGE_STUDIO_RECOVERY", "ignore");
        child.setProcessEnvironment(environment);
        child.start(QCoreApplication::applicationFilePath(), {"--crash-session", m_project});
        QVERIFY(child.waitForFinished(60000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        QVERIFY(QFileInfo::exists(recovery));
        QCOMPARE(readAll(m_sceneFile), m_original); // the document itself untouched
        MainWindow next;
        QString error;
        bool opened = openAnsweringRecovery(next, "accept", &error);
        QVERIFY2(opened, qPrintable(error));
        QCOMPARE(next.document().valueText("Guard2", "Transform", "position"), QString("3 0 -4"));
        QVERIFY(next.document().isModified());
        next.document().undoStack().undo();
        QVERIFY(next.save()); // saved: the recovery file goes
        QVERIFY(!QFileInfo::exists(recovery));
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void editedTemplatesAreRecoveredToo() {
        QString templateFile =
            m_tree.path() + "/packages/SilenceOfNight/templates/Samurai.ktemplate";
        QByteArray templateBefore = readAll(templateFile);
        auto crashing = std::make_unique<MainWindow>();
        QString error;
        QVERIFY(crashing->openProject(m_project, &error));
        QVERIFY(crashing->document().setTemplateValue("SilenceOfNight/Samurai", "Health",
                                                      "maxHealth", "150"));
        QVERIFY(crashing->document().createTemplate("SilenceOfNight", "Scout",
                                                    {"SilenceOfNight/Samurai"},
                                                    true) == "SilenceOfNight/Scout");
        QVERIFY(!crashing->document().createEntity("SilenceOfNight/Scout").isEmpty());
        QVERIFY(crashing->autosave().autosaveNow());
        QString recovery = crashing->autosave().recoveryFile();
        QCOMPARE(recoveredTemplateNames(crashing->autosave()),
                 QStringList({"SilenceOfNight/Samurai", "SilenceOfNight/Scout"}));
        QCOMPARE(readAll(templateFile), templateBefore); // the template's own file is untouched
        crashing.reset();                                // the crash

        qputenv("KAGE_STUDIO_RECOVERY", "accept");
        MainWindow recovered;
        bool opened = recovered.openProject(m_project, &error);
        qunsetenv("KAGE_STUDIO_RECOVERY");
        QVERIFY(opened);
        kage::studio::model::Document& doc = recovered.document();
        QCOMPARE(doc.templateValueText("SilenceOfNight/Samurai", "Health", "maxHealth"),
                 QString("150"));
        QCOMPARE(doc.valueText("Guard1", "Health", "maxHealth"), QString("150"));
        QVERIFY(doc.contains("Scout"));
        QCOMPARE(doc.valueText("Scout", "Health", "maxHealth"), QString("150"));
        QCOMPARE(doc.undoStack().index(), 1); // one step
        doc.undoStack().undo();
        QCOMPARE(doc.valueText("Guard1", "Health", "maxHealth"), QString("80"));
        QVERIFY(!doc.contains("Scout"));
        QVERIFY(recovered.save());
        QVERIFY(!QFileInfo::exists(recovery));
        QCOMPARE(readAll(templateFile), templateBefore);
        QCOMPARE(readAll(m_sceneFile), m_original);
        QVERIFY(!QFileInfo::exists(m_tree.path() +
                                   "/packages/SilenceOfNight/templates/Scout.ktemplate"));
    }

    void aCleanQuitKeepsTheRecoveryFile() {
        qputenv("KAGE_AUTOSAVE_INTERVAL_MS", "100");
        auto window = std::make_unique<MainWindow>();
        qunsetenv("KAGE_AUTOSAVE_INTERVAL_MS");
        QString error;
        QVERIFY(window->openProject(m_project, &error));
        QVERIFY(window->document().setProperty("House", "Transform", "position", "9 9 9"));
        QString recovery = window->autosave().recoveryFile();
        QFile::remove(recovery);
        QVERIFY(window->autosave().autosaveNow()); // this run wrote it, not an earlier test
        QVERIFY(readAll(recovery).contains("value=\"9 9 9\""));
        answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(window->close());
        window.reset();
        QVERIFY(QFileInfo::exists(recovery)); // only saving or declining removes it
        // ... marked as changes the user chose not to save, so the next start asks with "No".
        auto kept = kage::studio::model::Autosave::decode(readAll(recovery).toStdString());
        QVERIFY(kept && kept->discarded);
        QFile::remove(recovery);
    }

    void aKilledSessionsTemplateEditIsRecovered() {
        // SIGKILL after an autosave that wrote a scene and an edited template.
        QString recovery = kage::studio::model::Autosave::recoveryFileFor(m_sceneFile);
        kage::studio::model::Autosave::removeRecoveryOf(m_sceneFile);
        QProcess child;
        QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
        environment.insert("KAGE_AUTOSAVE_INTERVAL_MS", "100");
        environment.insert("KAGE_STUDIO_RECOVERY", "ignore");
        child.setProcessEnvironment(environment);
        child.start(QCoreApplication::applicationFilePath(),
                    {"--crash-session", m_project, "template"});
        QVERIFY(child.waitForFinished(60000));
        QCOMPARE(child.exitStatus(), QProcess::CrashExit);
        auto written = kage::studio::model::Autosave::decode(readAll(recovery).toStdString());
        QVERIFY(written);
        QCOMPARE(written->templates.size(), std::size_t(1)); // the scene and its template together
        QCOMPARE(written->templates.front().first, QString("SilenceOfNight/Samurai"));
        MainWindow next;
        QString error;
        bool opened = openAnsweringRecovery(next, "accept", &error);
        QVERIFY2(opened, qPrintable(error));
        QCOMPARE(next.document().valueText("Guard1", "Health", "maxHealth"), QString("155"));
        QCOMPARE(next.document().valueText("Guard2", "Transform", "position"), QString("3 0 -4"));
        undoAllOf(next.document());
        QVERIFY(next.save());
        QVERIFY(!QFileInfo::exists(recovery));
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void autosaveWritesTheSceneAndItsTemplatesAsOneFile() {
        auto window = std::make_unique<MainWindow>();
        QString error;
        QVERIFY(window->openProject(m_project, &error));
        kage::studio::model::Autosave& autosave = window->autosave();
        const QString recovery = autosave.recoveryFile();
        QVERIFY(window->document().setTemplateValue("SilenceOfNight/Samurai", "Health", "maxHealth",
                                                    "140"));
        // A template whose short name has "__" (allowed) comes back under its own name.
        QCOMPARE(window->document().createTemplate("SilenceOfNight", "Guard__Night",
                                                   {"SilenceOfNight/Samurai"}, true),
                 QString("SilenceOfNight/Guard__Night"));
        QVERIFY(autosave.autosaveNow());
        QCOMPARE(recoveredTemplateNames(autosave),
                 QStringList({"SilenceOfNight/Guard__Night", "SilenceOfNight/Samurai"}));
        // The next autosave replaces it: the new value, and no template that is no longer edited.
        window->document().undoStack().undo(); // the new template
        QVERIFY(window->document().setTemplateValue("SilenceOfNight/Samurai", "Health", "maxHealth",
                                                    "141"));
        QVERIFY(autosave.autosaveNow());
        auto kept = autosave.readRecovery();
        QVERIFY(kept);
        QCOMPARE(kept->templates.size(), std::size_t(1));
        QVERIFY(kept->templates.front().second.find("141") != std::string::npos);
        QCOMPARE(QString::fromStdString(kept->scene).toUtf8(),
                 QByteArray(window->document().serialize().c_str()));
        // A truncated file (a disk that filled up under another writer) is not taken for one.
        QByteArray whole = readAll(recovery);
        QVERIFY(writeAll(recovery, whole.left(whole.size() - 40)));
        QVERIFY(!autosave.readRecovery());
        QVERIFY(writeAll(recovery, whole));
        undoAllOf(window->document());
        QVERIFY(window->save());
        QVERIFY(!QFileInfo::exists(recovery));
    }

    void anUndoneTemplateEditLeavesItsFileAlone() {
        // The data model drops comments: a template edited and undone is not rewritten on save.
        QString templateFile =
            m_tree.path() + "/packages/SilenceOfNight/templates/Samurai.ktemplate";
        QByteArray original = readAll(templateFile);
        QByteArray commented =
            QByteArray(original).replace("<template", "<!-- written by hand -->\n<template");
        QVERIFY(writeAll(templateFile, commented));
        {
            auto window = std::make_unique<MainWindow>();
            QString error;
            QVERIFY(window->openProject(m_project, &error));
            kage::studio::model::Document& doc = window->document();
            QVERIFY(doc.setTemplateValue("SilenceOfNight/Samurai", "Health", "maxHealth", "99"));
            doc.undoStack().undo();
            QVERIFY(doc.editedTemplates().isEmpty()); // nothing to autosave either
            QVERIFY(doc.setProperty("House", "Transform", "position", "1 1 1"));
            QVERIFY(window->save());
            QCOMPARE(readAll(templateFile), commented);
            undoAllOf(doc);
            QVERIFY(window->save());
        }
        QVERIFY(writeAll(templateFile, original));
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void anEarlierVersionsRecoveryIsStillRead() {
        // Before one file held everything: the bare scene, templates in `<file>.templates/`.
        QString recovery = kage::studio::model::Autosave::recoveryFileFor(m_sceneFile);
        kage::studio::model::Autosave::removeRecoveryOf(m_sceneFile);
        QString templateFile =
            m_tree.path() + "/packages/SilenceOfNight/templates/Samurai.ktemplate";
        QVERIFY(QDir().mkpath(kage::studio::model::Autosave::stateDirectory()));
        QVERIFY(writeAll(recovery, readAll(m_sceneFile).replace("0 0 -6", "0 0 -8")));
        QVERIFY(QDir().mkpath(recovery + ".templates"));
        QVERIFY(writeAll(recovery + ".templates/SilenceOfNight__Samurai.ktemplate",
                         readAll(templateFile).replace("80", "160")));
        MainWindow next;
        QString error;
        bool opened = openAnsweringRecovery(next, "accept", &error);
        QVERIFY2(opened, qPrintable(error));
        QVERIFY(next.document().isModified());
        QCOMPARE(next.document().valueText("Guard1", "Health", "maxHealth"), QString("160"));
        undoAllOf(next.document());
        QVERIFY(next.save());
        QVERIFY(!QFileInfo::exists(recovery));
        QVERIFY(!QFileInfo::exists(recovery + ".templates"));
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void aRecoveryKeptForLaterIsMovedAsideNotOverwritten() {
        QString recovery = kage::studio::model::Autosave::recoveryFileFor(m_sceneFile);
        kage::studio::model::Autosave::removeRecoveryOf(m_sceneFile);
        QByteArray earlier = readAll(m_sceneFile).replace("0 0 -6", "0 0 -9");
        QVERIFY(QDir().mkpath(kage::studio::model::Autosave::stateDirectory()));
        QVERIFY(writeAll(recovery, earlier));
        auto window = std::make_unique<MainWindow>();
        QString error;
        bool opened = openAnsweringRecovery(*window, "ignore", &error);
        QVERIFY(opened);
        QVERIFY(window->document().setProperty("House", "Transform", "position", "6 6 6"));
        QVERIFY(window->autosave().autosaveNow());
        QVERIFY(readAll(recovery).contains("value=\"6 6 6\""));
        QDir state(kage::studio::model::Autosave::stateDirectory());
        QStringList aside =
            state.entryList({QFileInfo(recovery).fileName() + ".previous-*"}, QDir::Files);
        QCOMPARE(aside.size(), 1);
        QCOMPARE(readAll(state.filePath(aside.front())), earlier);
        QFile::remove(state.filePath(aside.front()));
        undoAllOf(window->document());
        QVERIFY(!window->autosave().autosaveNow()); // this session's own: removed again
        QVERIFY(!QFileInfo::exists(recovery));
        window.reset();
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void saveAsRemovesTheAutosaveOfTheOldName() {
        auto window = std::make_unique<MainWindow>();
        QString error;
        QVERIFY(window->openProject(m_project, &error));
        QString oldRecovery = window->autosave().recoveryFile();
        QVERIFY(window->document().setProperty("House", "Transform", "position", "1 2 3"));
        QVERIFY(window->autosave().autosaveNow());
        QVERIFY(QFileInfo::exists(oldRecovery));
        QString copy = m_tree.path() + "/packages/SilenceOfNight/scenes/VillageCopy.kscene";
        QVERIFY2(window->document().saveAs(copy, &error), qPrintable(error));
        QVERIFY(!QFileInfo::exists(oldRecovery));
        QVERIFY(!QFileInfo::exists(window->autosave().recoveryFile()));
        window.reset();
        QFile::remove(copy);
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void undoingToCleanRemovesOnlyThisSessionsAutosave() {
        QString recovery = kage::studio::model::Autosave::recoveryFileFor(m_sceneFile);
        kage::studio::model::Autosave::removeRecoveryOf(m_sceneFile);
        {
            // This session's own autosave goes when everything is undone.
            auto window = std::make_unique<MainWindow>();
            QString error;
            QVERIFY(window->openProject(m_project, &error));
            QVERIFY(window->document().setProperty("House", "Transform", "position", "4 4 4"));
            QVERIFY(window->autosave().autosaveNow());
            QVERIFY(QFileInfo::exists(recovery));
            undoAllOf(window->document());
            QVERIFY(!window->autosave().autosaveNow());
            QVERIFY(!QFileInfo::exists(recovery));
        }
        // A recovery kept at the start ("ignore") stays, however the session edits and undoes.
        QByteArray kept = readAll(m_sceneFile).replace("0 0 -6", "0 0 -7");
        QVERIFY(kept != m_original);
        QVERIFY(writeAll(recovery, kept));
        auto window = std::make_unique<MainWindow>();
        QString error;
        bool opened = openAnsweringRecovery(*window, "ignore", &error);
        QVERIFY(opened);
        QVERIFY(!window->document().isModified());
        QVERIFY(window->document().setProperty("House", "Transform", "position", "5 5 5"));
        undoAllOf(window->document());
        window->autosave().autosaveNow();
        QVERIFY(QFileInfo::exists(recovery));
        window.reset();
        QVERIFY(QFileInfo::exists(recovery));
        kage::studio::model::Autosave::removeRecoveryOf(m_sceneFile);
    }
};

/**
 * The session that crashes (run as a child process by the test): opens PROJECT, edits, waits
 * for the autosave timer to write the recovery file, then kills itself with SIGKILL — no
 * destructor, no close event, nothing flushed.
 */
int crashSession(const QString& project, bool editTemplate) {
    QCoreApplication::setOrganizationName("KageStudioPanelTest");
    MainWindow window;
    QString error;
    if (!window.openProject(project, &error)) return 3;
    window.show();
    if (!window.document().setProperty("Guard2", "Transform", "position", "3 0 -4")) return 4;
    if (editTemplate &&
        !window.document().setTemplateValue("SilenceOfNight/Samurai", "Health", "maxHealth", "155"))
        return 7;
    QElapsedTimer clock;
    clock.start();
    while (!QFileInfo::exists(window.autosave().recoveryFile())) {
        if (clock.elapsed() > 30000) return 5;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    std::raise(SIGKILL);
    return 6;
}

int main(int argc, char** argv) {
    prepareApplication();
    QApplication app(argc, argv);
    if ((argc == 3 || argc == 4) && QByteArray(argv[1]) == "--crash-session")
        return crashSession(QString::fromLocal8Bit(argv[2]), argc == 4);
    AutosaveTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "AutosaveTest.moc"
