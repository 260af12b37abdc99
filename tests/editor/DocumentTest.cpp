// The studio's document model without a window: open, edit, undo, save, byte for byte.
#include "editor/model/Document.h"
#include "editor/model/SceneConsole.h"

#include "runtime/engine/Engine.h"
#include "runtime/io/Schema.h"
#include "runtime/io/Xml.h"

#include <QFile>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QtTest>

using kage::engine::registerBuiltinModules;
using kage::studio::model::Document;
using kage::studio::model::SceneConsole;

namespace {

QString demoProject() {
    return QString::fromStdString(kage::io::dataRoot()) + "/projects/SilenceOfNight";
}

QByteArray readAll(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) return {};
    return file.readAll();
}

} // namespace

class DocumentTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QByteArray m_original;

    bool open(Document& document) {
        QString error;
        bool ok = document.openProject(demoProject(), {}, &error);
        if (!ok) qWarning("%s", qPrintable(error));
        return ok;
    }
    QByteArray saveCopy(Document& document, const QString& name) {
        QString path = m_dir.filePath(name);
        QString error;
        if (!document.saveAs(path, &error)) qWarning("%s", qPrintable(error));
        return readAll(path);
    }

private Q_SLOTS:
    void initTestCase() {
        QVERIFY(m_dir.isValid());
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        m_original = readAll(document.sceneFile());
        QVERIFY(!m_original.isEmpty());
    }

    void opensTheDemoWithRegistriesAndTemplates() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QVERIFY(document.contains("Guard1"));
        QVERIFY(document.contains("priPhysics"));
        QVERIFY(document.locate("priPhysics").primary);
        QVERIFY(document.registries().componentTypes.find("Transform"));
        QVERIFY(document.templates().find("SilenceOfNight/Samurai"));
        QVERIFY(document.placeableTemplates().contains("SilenceOfNight/Samurai"));
        QVERIFY(!document.placeableTemplates().contains("Base/SimpleObject")); // complete="false"
        QVERIFY(!document.isModified());
    }

    void theHostGivesTheCompiledInModules() {
        // The model links no engine: without its host's modules the demo's templates name
        // unknown component types, and the host's function fills each open's fresh registries.
        Document bare(nullptr);
        QString error;
        QVERIFY(!bare.openProject(demoProject(), {}, &error));
        QVERIFY2(error.contains("unknown component type"), qPrintable(error));
        QVERIFY(!bare.isOpen());
        static int registrations = 0;
        registrations = 0;
        Document counted([](kage::scene::Registries& registries) {
            ++registrations;
            registerBuiltinModules(registries);
        });
        QVERIFY(open(counted));
        QVERIFY(counted.openScene(counted.scenePackagePath()));
        QCOMPARE(registrations, 2);
    }

    void savingAnUnchangedSceneReproducesItByteForByte() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QCOMPARE(QByteArray::fromStdString(document.serialize()), m_original);
        QCOMPARE(saveCopy(document, "unchanged.kscene"), m_original);
    }

    void valuesAndTheirOrigins() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QCOMPARE(document.valueText("Guard1", "Transform", "position"), QString("-6 0 0"));
        QCOMPARE(document.origin("Guard1", "Transform", "position").kind,
                 kage::scene::ValueOrigin::Kind::Override);
        QCOMPARE(document.valueText("Guard1", "Health", "maxHealth"), QString("80"));
        auto fromTemplate = document.origin("Guard1", "Health", "maxHealth");
        QCOMPARE(fromTemplate.kind, kage::scene::ValueOrigin::Kind::Template);
        QCOMPARE(QString::fromStdString(fromTemplate.templateName),
                 QString("SilenceOfNight/Samurai"));
        QCOMPARE(document.origin("Guard1", "Transform", "scale").kind,
                 kage::scene::ValueOrigin::Kind::TypeDefault);
    }

    void setOverrideIsInTheSavedFile() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QString error;
        QVERIFY2(document.setProperty("Guard1", "Health", "maxHealth", "120", &error),
                 qPrintable(error));
        QCOMPARE(document.origin("Guard1", "Health", "maxHealth").kind,
                 kage::scene::ValueOrigin::Kind::Override);
        QByteArray saved = saveCopy(document, "override.kscene");
        QVERIFY(saved.contains("<component name=\"Health\">\n                <property "
                               "name=\"maxHealth\" value=\"120\"/>"));
        // The saved file is a valid scene that says the same.
        kage::core::Diagnostics diagnostics;
        auto scene =
            kage::scene::loadScene(m_dir.filePath("override.kscene").toStdString(), diagnostics);
        QVERIFY2(scene, diagnostics.toString().c_str());
        QCOMPARE(
            QString::fromStdString(scene->find("Guard1")->override("Health", "maxHealth")->text),
            QString("120"));
        QVERIFY(!document.isModified());
    }

    void valuesAreCheckedAndStoredCanonically() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QString error;
        QVERIFY(!document.setProperty("Guard1", "Health", "maxHealth", "lots", &error));
        QVERIFY(!error.isEmpty());
        QVERIFY(!document.setProperty("Guard1", "Transform", "scale", "0 0 0",
                                      &error)); // below the range
        QVERIFY(!document.setProperty("Guard1", "Nope", "x", "1", &error));
        QCOMPARE(document.undoStack().count(), 0);
        QVERIFY(document.setProperty("Guard1", "Transform", "position", "(1.50,2,3)", &error));
        QCOMPARE(document.valueText("Guard1", "Transform", "position"), QString("1.5 2 3"));
    }

    void resetToTemplate() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QVERIFY(document.setProperty("Guard2", "Health", "maxHealth", "5"));
        QVERIFY(document.resetProperty("Guard2", "Health", "maxHealth"));
        QCOMPARE(document.valueText("Guard2", "Health", "maxHealth"), QString("80"));
        QCOMPARE(QByteArray::fromStdString(document.serialize()), m_original);
        // Resetting the only override of a section written in the file removes the section.
        QVERIFY(document.resetProperty("House", "Transform", "position"));
        QVERIFY(!QByteArray::fromStdString(document.serialize()).contains("value=\"0 0 -6\""));
        QCOMPARE(document.valueText("House", "Transform", "position"), QString("0 0 0"));
    }

    void renameUpdatesEntityLinksInheritedFromTemplates() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        const std::string before = document.serialize();
        QString error;
        QVERIFY(!document.renameEntity("Guard1", "this", &error)); // `@this.X` is the own entity
        QVERIFY(error.contains("reserved"));
        // Base/Guard's `aiManager="priAI"` reaches the guards from a template: renaming priAI
        // gives each guard the new name as an override (the template is other scenes' too).
        QCOMPARE(document.valueText("Guard1", "Agent", "aiManager"), QString("priAI"));
        QCOMPARE(document.referencesTo("priAI"), (QStringList{"Guard1", "Guard2"}));
        QVERIFY2(document.renameEntity("priAI", "HQ", &error), qPrintable(error));
        QCOMPARE(document.valueText("Guard1", "Agent", "aiManager"), QString("HQ"));
        QCOMPARE(document.valueText("Guard2", "Agent", "aiManager"), QString("HQ"));
        QCOMPARE(document.undoStack().count(), 1); // one step for the rename and its links
        document.undoStack().undo();
        QCOMPARE(document.valueText("Guard1", "Agent", "aiManager"), QString("priAI"));
        QCOMPARE(document.serialize(), before);
    }

    void renameKeepsNamesUnique() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        document.setSelection({"Guard1"});
        QString error;
        QVERIFY(!document.renameEntity("Guard1", "Guard2", &error));
        QVERIFY(error.contains("already exists"));
        QVERIFY(!document.renameEntity("Guard1", "two words", &error));
        QVERIFY(!document.renameEntity("Guard1", "", &error));
        QVERIFY(!document.renameEntity("Guard1", "priPhysics", &error)); // primary names count too
        QCOMPARE(document.undoStack().count(), 0);
        QSignalSpy renamed(&document, &Document::entityRenamed);
        QVERIFY(document.renameEntity("Guard1", "Sentry", &error));
        QCOMPARE(renamed.count(), 1);
        QVERIFY(document.contains("Sentry") && !document.contains("Guard1"));
        QCOMPARE(document.selection(), QStringList{"Sentry"});
        QCOMPARE(document.uniqueName("Guard2"), QString("Guard3"));
        QCOMPARE(document.uniqueName("Lantern"), QString("Lantern"));
        QString created = document.createEntity("SilenceOfNight/Samurai", &error);
        QCOMPARE(created, QString("Samurai"));
        QCOMPARE(document.createEntity("SilenceOfNight/Samurai"), QString("Samurai2"));
        QVERIFY(document.createEntity("Base/SimpleObject", &error).isEmpty()); // only a parent
    }

    void modifiedFlagFollowsTheCleanState() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QSignalSpy modified(&document, &Document::modifiedChanged);
        QVERIFY(!document.isModified());
        QVERIFY(document.setProperty("Player", "Transform", "position", "1 0 15"));
        QVERIFY(document.isModified());
        QCOMPARE(modified.count(), 1);
        QCOMPARE(modified.last().at(0).toBool(), true);
        document.undoStack().undo();
        QVERIFY(!document.isModified());
        QCOMPARE(modified.last().at(0).toBool(), false);
        document.undoStack().redo();
        QVERIFY(document.isModified());
        saveCopy(document, "modified.kscene");
        QVERIFY(!document.isModified());
        document.undoStack().undo(); // back before the save
        QVERIFY(document.isModified());
    }

    void aDragIsOneUndoStep() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        for (int x = 1; x <= 5; ++x)
            QVERIFY(document.setProperty("Guard1", "Transform", "position",
                                         QString("%1 0 0").arg(x), nullptr, true));
        QCOMPARE(document.undoStack().count(), 1);
        QCOMPARE(document.valueText("Guard1", "Transform", "position"), QString("5 0 0"));
        QVERIFY(document.setProperty("Guard1", "Transform", "scale", "2 2 2", nullptr,
                                     true)); // another property
        QCOMPARE(document.undoStack().count(), 2);
        document.undoStack().undo();
        document.undoStack().undo();
        QCOMPARE(document.valueText("Guard1", "Transform", "position"), QString("-6 0 0"));
        QVERIFY(!document.isModified());
    }

    void undoingEveryEditGivesTheSameFile() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        QString error;
        QVERIFY(document.setProperty("Guard1", "Transform", "position", "1 0 1"));
        QVERIFY(document.setProperty("Ground", "Mesh", "visible", "false"));
        QVERIFY(document.resetProperty("Guard2", "Transform", "rotation"));
        QVERIFY(document.resetProperty("priScore", "Score", "target"));
        QVERIFY(document.renameEntity("House", "Dojo", &error));
        QString guard = document.createEntity("SilenceOfNight/Samurai", &error);
        QVERIFY(!guard.isEmpty());
        QVERIFY(document.setProperty(guard, "Transform", "position", "3 0 3"));
        QCOMPARE(document.duplicateEntities({"Guard1", "Player"}).size(), 2);
        QVERIFY2(document.addComponent("Moon", "Tags", "Tags", &error), qPrintable(error));
        QVERIFY(document.setProperty("Moon", "Tags", "tags", "sky night"));
        QVERIFY(!document.removeComponent("Moon", "Transform", &error)); // from the template
        QVERIFY(document.addComponent("Start", "Extra", "Tags", &error));
        QVERIFY(document.removeComponent("Start", "Extra", &error));
        QVERIFY(document.removeEntities({"Guard2", "priMusic"}));
        QVERIFY(!document.contains("Guard2") && !document.contains("priMusic"));

        QByteArray edited = saveCopy(document, "edited.kscene");
        QVERIFY(edited != m_original);
        QVERIFY(edited.contains("<entity name=\"Dojo\""));
        QVERIFY(edited.contains("<component name=\"Tags\" type=\"Tags\">"));
        kage::core::Diagnostics diagnostics;
        QVERIFY2(kage::scene::loadScene(m_dir.filePath("edited.kscene").toStdString(), diagnostics),
                 diagnostics.toString().c_str());

        while (document.undoStack().canUndo())
            document.undoStack().undo();
        QCOMPARE(QByteArray::fromStdString(document.serialize()), m_original);
        QCOMPARE(saveCopy(document, "undone.kscene"), m_original);
        while (document.undoStack().canRedo())
            document.undoStack().redo();
        QCOMPARE(QByteArray::fromStdString(document.serialize()), edited);
    }

    void selectionDropsRemovedEntities() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        document.setSelection({"Guard1", "Guard2", "NoSuchEntity"});
        QCOMPARE(document.selection(), (QStringList{"Guard1", "Guard2"}));
        QCOMPARE(document.currentEntity(), QString("Guard1"));
        QSignalSpy canUndo(&document.undoStack(), &kage::studio::model::UndoStack::canUndoChanged);
        QVERIFY(document.removeEntities({"Guard1"}));
        QVERIFY(!canUndo.isEmpty());
        QCOMPARE(canUndo.last().at(0).toBool(), true); // announced once the macro closed
        QCOMPARE(document.selection(), QStringList{"Guard2"});
        QCOMPARE(document.undoStack().count(), 1); // one macro
    }

    void consoleReadsAndWritesThroughUndo() {
        Document document(registerBuiltinModules);
        QVERIFY(open(document));
        SceneConsole console(document);
        auto read = console.execute("Guard1.Health.maxHealth");
        QVERIFY(read.ok);
        QCOMPARE(read.text, QString("80"));
        auto write = console.execute("Guard1.Health.maxHealth 95 # stronger");
        QVERIFY2(write.ok, qPrintable(write.text));
        QCOMPARE(document.valueText("Guard1", "Health", "maxHealth"), QString("95"));
        QCOMPARE(document.undoStack().count(), 1);
        auto typo = console.execute("Guard1.Helth.maxHealth 1");
        QVERIFY(!typo.ok);
        QVERIFY(typo.text.contains("Health")); // did you mean
        QVERIFY(!console.execute("Nobody.Health.maxHealth").ok);
        document.undoStack().undo();
        QCOMPARE(QByteArray::fromStdString(document.serialize()), m_original);
    }
};

QTEST_GUILESS_MAIN(DocumentTest)
#include "DocumentTest.moc"
