// The studio's panels in a real window (xvfb-run): project browser, template editor, inspector
// with several entities, commands and pickers, rename with references, comments kept on save,
// command palette, recent projects, LOD generation with cancel, and autosave with recovery after
// a simulated crash.
#include "editor/model/Autosave.h"
#include "editor/ui/CommandPalette.h"
#include "editor/ui/Inspector.h"
#include "editor/ui/LodPanel.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/ProjectBrowser.h"
#include "editor/ui/PropertyEditors.h"
#include "editor/ui/TemplateEditor.h"
#include "editor/viewport/SceneViewport.h"

#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"
#include "runtime/io/Schema.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QDirIterator>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGroupBox>
#include <QInputDialog>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QPointer>
#include <QProcess>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QToolButton>
#include <QTreeWidget>
#include <QtTest>

#include <csignal>

using kage::studio::ui::MainWindow;

namespace {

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

QStringList recoveredTemplateNames(const kage::studio::model::Autosave& autosave) {
    QStringList names;
    if (auto kept = autosave.readRecovery())
        for (const auto& entry : kept->templates)
            names << entry.first;
    return names;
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

/** Clicks `button` of the next modal message box, shortly after the call that opens it. */
void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr) {
    QTimer::singleShot(300, [button, text] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            if (text) *text = box->text();
            box->button(button)->click();
        }
    });
}

} // namespace

class PanelTest : public QObject {
    Q_OBJECT

private:
    QTemporaryDir m_tree;
    QString m_project;
    QString m_sceneFile;
    QByteArray m_original;
    std::unique_ptr<MainWindow> m_window;

    kage::studio::model::Document& document() { return m_window->document(); }
    void undoAll() { undoAllOf(document()); }
    static void undoAllOf(kage::studio::model::Document& doc) {
        while (doc.undoStack().canUndo())
            doc.undoStack().undo();
    }
    QDoubleSpinBox* spinOf(kage::studio::ui::PropertyEditor* editor, int index = 0) {
        if (!editor) return nullptr;
        auto spins = editor->findChildren<QDoubleSpinBox*>();
        return index < spins.size() ? spins[index] : nullptr;
    }
    static QCheckBox* shownCheckBox(QWidget* parent) {
        for (QCheckBox* box : parent->findChildren<QCheckBox*>())
            if (!box->isHidden()) return box;
        return nullptr;
    }
    void saveAndCompareWithOriginal() {
        undoAll();
        QVERIFY(m_window->save());
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

private Q_SLOTS:
    void initTestCase() {
        QCoreApplication::setOrganizationName("KageStudioPanelTest");
        QVERIFY(m_tree.isValid());
        QVERIFY(qEnvironmentVariableIsSet("XDG_STATE_HOME")); // never the user's own state folder
        // QSettings().clear() below must never clear the user's own settings.
        QVERIFY(qEnvironmentVariableIsSet("XDG_CONFIG_HOME"));
        QVERIFY(QSettings().fileName().startsWith(qEnvironmentVariable("XDG_CONFIG_HOME")));
        QSettings().clear();
        QDir(kage::studio::model::Autosave::stateDirectory()).removeRecursively();
        QString root = QString::fromStdString(kage::io::dataRoot());
        QVERIFY(copyTree(root + "/projects", m_tree.path() + "/projects"));
        QVERIFY(copyTree(root + "/packages", m_tree.path() + "/packages"));
        m_project = m_tree.path() + "/projects/SilenceOfNight";
        m_sceneFile = m_tree.path() + "/packages/SilenceOfNight/scenes/Village.kscene";
        m_original = readAll(m_sceneFile);
        QVERIFY(!m_original.isEmpty());
        m_window = std::make_unique<MainWindow>();
        QString error;
        QVERIFY2(m_window->openProject(m_project, &error), qPrintable(error));
        m_window->resize(1400, 860);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void cleanup() {
        if (m_window) {
            undoAll();
            document().setSelection({});
        }
    }

    void cleanupTestCase() {
        if (!m_window) return;
        undoAll();
        document().undoStack().setClean();
        m_window->close();
        m_window.reset();
    }

    void projectBrowserListsPackagesByKind() {
        auto* browser = m_window->projectBrowser();
        QTreeWidget* tree = browser->view();
        QStringList packages;
        for (int i = 0; i < tree->topLevelItemCount(); ++i)
            packages << tree->topLevelItem(i)->text(0);
        QCOMPARE(packages, (QStringList{"Base", "Reference", "SilenceOfNight"}));
        QTreeWidgetItem* village = browser->findItem("SilenceOfNight/scenes/Village.kscene");
        QVERIFY(village);
        QVERIFY(village->parent()->text(0).startsWith("Scenes"));
        QTreeWidgetItem* guard = browser->findItem("SilenceOfNight/meshes/guard.obj");
        QVERIFY(guard && guard->parent()->text(0).startsWith("Meshes"));
        QTreeWidgetItem* samurai = browser->findItem("SilenceOfNight/Samurai");
        QVERIFY(samurai && samurai->parent()->text(0).startsWith("Templates"));
        // The filter keeps matches (and their package and kind).
        browser->filter()->setText("guard.obj");
        QVERIFY(!guard->isHidden() && !guard->parent()->isHidden());
        QVERIFY(village->isHidden());
        browser->filter()->clear();
        QVERIFY(!village->isHidden());
        // Another asset is described: its file, and a mesh's triangles.
        QString line = browser->describe("SilenceOfNight/meshes/guard.obj", "meshes");
        QVERIFY2(line.contains("guard.obj") && line.contains("triangles"), qPrintable(line));
    }

    void draggingATemplateCarriesItsName() {
        auto* browser = m_window->projectBrowser();
        QTreeWidgetItem* samurai = browser->findItem("SilenceOfNight/Samurai");
        QVERIFY(samurai->flags() & Qt::ItemIsDragEnabled);
        QVERIFY(!(browser->findItem("SilenceOfNight/meshes/guard.obj")->flags() &
                  Qt::ItemIsDragEnabled));
        // The MIME data the tree's drag carries (a real drag cannot be driven under Xvfb).
        QAbstractItemModel* model = browser->view()->model();
        browser->view()->setCurrentItem(samurai);
        QModelIndex index = browser->view()->currentIndex();
        std::unique_ptr<QMimeData> data(model->mimeData({index}));
        QVERIFY(data);
        QVERIFY(data->hasFormat(kage::studio::ui::kTemplateMimeType));
        QCOMPARE(QString::fromUtf8(data->data(kage::studio::ui::kTemplateMimeType)),
                 QString("SilenceOfNight/Samurai"));
    }

    void doubleClickingATemplateOpensTheTemplateEditor() {
        auto* browser = m_window->projectBrowser();
        browser->activate(browser->findItem("SilenceOfNight/Samurai"));
        QCOMPARE(m_window->templateEditor()->currentTemplate(), QString("SilenceOfNight/Samurai"));
        QVERIFY(m_window->templateEditor()->parentsField()->text() == "Base/Guard");
        // The tree shows the inheritance: Samurai under Base/Guard.
        QList<QTreeWidgetItem*> hits =
            m_window->templateEditor()->tree()->findItems("Samurai", Qt::MatchRecursive);
        QVERIFY(!hits.isEmpty());
        QVERIFY(hits.front()->parent());
        QCOMPARE(hits.front()->parent()->data(0, Qt::UserRole).toString(), QString("Base/Guard"));
        // A reference value of a template has the reference picker too.
        m_window->templateEditor()->showTemplate("Base/Camera");
        QVERIFY(m_window->templateEditor()->editor("Camera", "follow"));
        QVERIFY(
            m_window->templateEditor()->editor("Camera", "follow")->findChild<QObject*>("picker"));
    }

    void templateEditReachesInstancesAndIsUndoable() {
        // Guard2 overrides maxHealth; Guard1 does not.
        QVERIFY(document().setProperty("Guard2", "Health", "maxHealth", "95"));
        auto* editor = m_window->templateEditor();
        editor->showTemplate("SilenceOfNight/Samurai");
        QCOMPARE(editor->originText("Health", "maxHealth"), QString("<b>set here</b>"));
        QCOMPARE(editor->originText("Health", "regeneration").isEmpty(), true); // no such property
        QSignalSpy changed(&document(), &kage::studio::model::Document::entityChanged);
        QDoubleSpinBox* spin = spinOf(editor->editor("Health", "maxHealth"));
        QVERIFY(spin);
        spin->setValue(120);
        QCOMPARE(document().valueText("Guard1", "Health", "maxHealth"), QString("120"));
        QCOMPARE(document().valueText("Guard2", "Health", "maxHealth"),
                 QString("95")); // its override wins
        QStringList notified;
        for (const QList<QVariant>& call : changed)
            notified << call.at(0).toString();
        QVERIFY(notified.contains("Guard1") && notified.contains("Guard2"));
        QVERIFY(!notified.contains("House"));
        // The inspector of an instance shows the new template value.
        document().setSelection({"Guard1"});
        QCOMPARE(spinOf(m_window->inspector()->editor("Health", "maxHealth"))->value(), 120.0);
        // Saving writes the template's canonical file; undo brings both files back.
        QString templateFile =
            m_tree.path() + "/packages/SilenceOfNight/templates/Samurai.ktemplate";
        QByteArray templateBefore = readAll(templateFile);
        QVERIFY(m_window->save());
        QVERIFY(readAll(templateFile).contains("<property name=\"maxHealth\" value=\"120\"/>"));
        document().undoStack().undo();
        QCOMPARE(document().valueText("Guard1", "Health", "maxHealth"), QString("80"));
        undoAll();
        QVERIFY(m_window->save());
        QCOMPARE(readAll(templateFile), templateBefore);
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void typingInTheTemplateEditorKeepsItsWidgets() {
        // An edit of the shown template must not rebuild the editor inside the spin box's own
        // signal (stepBy would go on in a deleted widget, and focus would be lost per key).
        auto* editor = m_window->templateEditor();
        editor->showTemplate("SilenceOfNight/Samurai");
        QPointer<kage::studio::ui::PropertyEditor> row = editor->editor("Health", "maxHealth");
        QPointer<QDoubleSpinBox> spin = spinOf(row);
        QVERIFY(spin);
        double before = spin->value();
        spin->setFocus();
        QTest::keyClick(spin, Qt::Key_Up);
        QTest::keyClick(spin, Qt::Key_Up);
        QCoreApplication::processEvents(); // a deferred deletion would happen here
        QVERIFY(spin);
        QCOMPARE(editor->editor("Health", "maxHealth"), row.data());
        QCOMPARE(document().templateValueText("SilenceOfNight/Samurai", "Health", "maxHealth"),
                 QString::number(before + 2 * spin->singleStep()));
        QCOMPARE(spin->value(), before + 2 * spin->singleStep());
        // The placeable box and the parents field stay too; the shown values follow undo.
        QPointer<QCheckBox> placeable = editor->findChild<QCheckBox*>();
        QVERIFY(placeable);
        bool wasComplete = placeable->isChecked();
        QTest::mouseClick(placeable, Qt::LeftButton, {}, QPoint(8, placeable->height() / 2));
        QCoreApplication::processEvents();
        QVERIFY(placeable);
        QCOMPARE(shownCheckBox(editor), placeable.data());
        QCOMPARE(placeable->isChecked(), !wasComplete);
        document().undoStack().undo();
        QTRY_VERIFY(shownCheckBox(editor) && shownCheckBox(editor)->isChecked() == wasComplete);
        undoAll();
        QCOMPARE(spinOf(editor->editor("Health", "maxHealth"))->value(), before);
    }

    void deriveAndCreateTemplates() {
        auto* editor = m_window->templateEditor();
        QString name =
            editor->createTemplate("SilenceOfNight", "Captain", {"SilenceOfNight/Samurai"});
        QCOMPARE(name, QString("SilenceOfNight/Captain"));
        QCOMPARE(editor->currentTemplate(), name);
        QCOMPARE(editor->originText("Health", "maxHealth"), QString("Samurai")); // inherited
        QVERIFY(document().setTemplateValue(name, "Health", "maxHealth", "200"));
        QString placed = document().createEntity(name);
        QCOMPARE(document().valueText(placed, "Health", "maxHealth"), QString("200"));
        QVERIFY(m_window->projectBrowser()->findItem(name)); // listed before it is saved
        // Multiple ordered parents; a cycle is refused.
        QString error;
        QVERIFY(!document().setTemplateParents("SilenceOfNight/Samurai", {name}, &error));
        QVERIFY2(error.contains("cycle") || error.contains("Captain"), qPrintable(error));
        QVERIFY(
            document().setTemplateParents(name, {"SilenceOfNight/Samurai", "Base/Camera"}, &error));
        QCOMPARE(document().templateComponents(name).back().typeName, QString("Camera"));
        QVERIFY(editor->createTemplate("SilenceOfNight", "Captain", {}).isEmpty()); // taken
        QVERIFY(m_window->save());
        QString file = m_tree.path() + "/packages/SilenceOfNight/templates/Captain.ktemplate";
        QByteArray text = readAll(file);
        QVERIFY(text.contains(
            "<parent name=\"SilenceOfNight/Samurai\"/>\n    <parent name=\"Base/Camera\"/>"));
        QVERIFY(text.contains("<property name=\"maxHealth\" value=\"200\"/>"));
        undoAll();
        QVERIFY(m_window->save());
        QVERIFY(!QFileInfo::exists(file)); // created by this session, undone, gone again
        QCOMPARE(readAll(m_sceneFile), m_original);
    }

    void inspectorEditsSeveralEntities() {
        QVERIFY(document().setProperty("Guard2", "Health", "maxHealth", "60"));
        document().setSelection({"Guard1", "Guard2"});
        auto* inspector = m_window->inspector();
        QCOMPARE(inspector->shownEntities(), (QStringList{"Guard1", "Guard2"}));
        QVERIFY(inspector->editor("Health", "maxHealth"));
        QVERIFY(inspector->editor("Health", "maxHealth")->isMixed());
        QCOMPARE(inspector->originText("Health", "maxHealth"), QString("<i>mixed</i>"));
        QVERIFY(!inspector->editor("Transform", "scale")->isMixed()); // both 1 1 1
        // A mixed flag is a partially checked box; a click sets it on both, one step.
        QVERIFY(document().setProperty("Guard1", "Mesh", "castShadows", "false"));
        auto* shadows = inspector->editor("Mesh", "castShadows")->findChild<QCheckBox*>();
        QVERIFY(shadows);
        QCOMPARE(shadows->checkState(), Qt::PartiallyChecked);
        int before = document().undoStack().index();
        QTest::mouseClick(shadows, Qt::LeftButton, {}, QPoint(8, shadows->height() / 2));
        QCOMPARE(document().undoStack().index(), before + 1);
        QCOMPARE(document().valueText("Guard1", "Mesh", "castShadows"),
                 document().valueText("Guard2", "Mesh", "castShadows"));
        QVERIFY(shadows->checkState() != Qt::PartiallyChecked);
        document().undoStack().undo();
        document().undoStack().undo();
        // With the House too, only the shared components are shown.
        document().setSelection({"Guard1", "Guard2", "House"});
        QVERIFY(!inspector->editor("Health", "maxHealth"));
        QVERIFY(inspector->editor("Transform", "position"));
        document().setSelection({"Guard1", "Guard2"});
        int steps = document().undoStack().index();
        QDoubleSpinBox* spin = spinOf(inspector->editor("Health", "maxHealth"));
        spin->setValue(42);
        QCOMPARE(document().valueText("Guard1", "Health", "maxHealth"), QString("42"));
        QCOMPARE(document().valueText("Guard2", "Health", "maxHealth"), QString("42"));
        QCOMPARE(document().undoStack().index(), steps + 1); // one step for both
        QVERIFY(!inspector->editor("Health", "maxHealth")->isMixed());
        QVERIFY(m_window->save());
        QByteArray saved = readAll(m_sceneFile);
        QCOMPARE(saved.count("<property name=\"maxHealth\" value=\"42\"/>"), 2);
        document().undoStack().undo();
        QCOMPARE(document().valueText("Guard1", "Health", "maxHealth"), QString("80"));
        QCOMPARE(document().valueText("Guard2", "Health", "maxHealth"), QString("60"));
        saveAndCompareWithOriginal();
    }

    void multiEditOfOneVectorComponentKeepsTheOthers() {
        QVERIFY(document().setProperty("Guard1", "Transform", "position", "1 0 2"));
        QVERIFY(document().setProperty("Guard2", "Transform", "position", "5 0.5 -3"));
        document().setSelection({"Guard1", "Guard2"});
        auto* inspector = m_window->inspector();
        QVERIFY(inspector->editor("Transform", "position")->isMixed());
        int steps = document().undoStack().index();
        spinOf(inspector->editor("Transform", "position"), 0)->setValue(10);
        QCOMPARE(document().valueText("Guard1", "Transform", "position"), QString("10 0 2"));
        QCOMPARE(document().valueText("Guard2", "Transform", "position"), QString("10 0.5 -3"));
        QCOMPARE(document().undoStack().index(), steps + 1); // one step for both
        // Rotations: the edited angle is set on each, the others stay each entity's own.
        QVERIFY(
            document().setProperty("Guard1", "Transform", "rotation", "0.9238795 0 0.3826834 0"));
        QVERIFY(document().setProperty("Guard2", "Transform", "rotation", "1 0 0 0"));
        QVERIFY(inspector->editor("Transform", "rotation")->isMixed());
        spinOf(inspector->editor("Transform", "rotation"), 2)->setValue(30);
        document().setSelection({"Guard1"});
        QCOMPARE(spinOf(inspector->editor("Transform", "rotation"), 1)->value(), 45.0);
        QCOMPARE(spinOf(inspector->editor("Transform", "rotation"), 2)->value(), 30.0);
        document().setSelection({"Guard2"});
        QCOMPARE(spinOf(inspector->editor("Transform", "rotation"), 1)->value(), 0.0);
        QCOMPARE(spinOf(inspector->editor("Transform", "rotation"), 2)->value(), 30.0);
        while (document().undoStack().index() > steps)
            document().undoStack().undo();
        QCOMPARE(document().valueText("Guard1", "Transform", "position"), QString("1 0 2"));
        QCOMPARE(document().valueText("Guard2", "Transform", "position"), QString("5 0.5 -3"));
        saveAndCompareWithOriginal();
    }

    void inspectorButtonsOutliveTheirClick() {
        // Adding or removing a component rebuilds the inspector; the button clicked must not be
        // deleted inside its own clicked() (a later receiver of the click would never run).
        document().setSelection({"House"});
        auto* inspector = m_window->inspector();
        QPushButton* add = nullptr;
        for (QPushButton* button : inspector->findChildren<QPushButton*>())
            if (button->text() == "Add" && !button->isHidden()) add = button;
        QVERIFY(add);
        auto* types = add->parentWidget()->findChild<QComboBox*>();
        QVERIFY(types);
        types->setCurrentText("Health");
        bool laterReceiverRan = false;
        connect(add, &QPushButton::clicked, this, [&] { laterReceiverRan = true; });
        QTest::mouseClick(add, Qt::LeftButton);
        QVERIFY(laterReceiverRan);
        QVERIFY(inspector->editor("Health", "maxHealth")); // the rebuilt view has it
        QPushButton* remove = nullptr;
        for (QPushButton* button :
             inspector->findChild<QGroupBox*>("component:Health")->findChildren<QPushButton*>())
            if (button->text().startsWith("Remove")) remove = button;
        QVERIFY(remove);
        laterReceiverRan = false;
        connect(remove, &QPushButton::clicked, this, [&] { laterReceiverRan = true; });
        QTest::mouseClick(remove, Qt::LeftButton);
        QVERIFY(laterReceiverRan);
        QVERIFY(!inspector->editor("Health", "maxHealth"));
        saveAndCompareWithOriginal();
    }

    void assetPickerListsFilesAddedLater() {
        document().setSelection({"House"});
        auto* editor = m_window->inspector()->editor("Mesh", "mesh");
        QVERIFY(editor);
        auto* picker = editor->findChild<QToolButton*>("picker");
        QVERIFY(picker);
        QString late = m_tree.path() + "/packages/SilenceOfNight/meshes/late.obj";
        QVERIFY(writeAll(late, QByteArray::fromStdString(
                                   kage::geometry::writeObj(kage::geometry::makeBox({1, 1, 1})))));
        QStringList offered;
        QTimer::singleShot(300, [&offered] {
            if (auto* dialog = qobject_cast<QInputDialog*>(QApplication::activeModalWidget())) {
                offered = dialog->comboBoxItems();
                dialog->reject();
            }
        });
        QTest::mouseClick(picker, Qt::LeftButton);
        QFile::remove(late);
        QVERIFY2(offered.contains("SilenceOfNight/meshes/late.obj"), qPrintable(offered.join(",")));
        // "Wavefront .obj" in a description means a mesh.
        kage::scene::PropertyDesc desc{.name = "shape", .doc = "a Wavefront .obj file"};
        QCOMPARE(kage::studio::ui::assetFoldersFor(desc), QStringList{"meshes"});
    }

    void commandButtonsRunOnEverySelectedEntity() {
        document().setSelection({"Guard1", "Guard2"});
        auto* inspector = m_window->inspector();
        QPushButton* run = inspector->commandButton("Health", "TakeDamage");
        QVERIFY(run && run->isEnabled());
        inspector->commandArguments("Health", "TakeDamage").front()->setText("25");
        int steps = document().undoStack().index();
        QTest::mouseClick(run, Qt::LeftButton);
        QCOMPARE(document().valueText("Guard1", "Health", "health"), QString("55"));
        QCOMPARE(document().valueText("Guard2", "Health", "health"), QString("55"));
        QCOMPARE(document().undoStack().index(), steps + 1);
        document().undoStack().undo();
        QCOMPARE(document().valueText("Guard1", "Health", "health"), QString("80"));
    }

    void assetPickerIsLimitedByKind() {
        const kage::scene::ComponentType* mesh =
            document().registries().componentTypes.find("Mesh");
        QVERIFY(mesh);
        QStringList choices = kage::studio::ui::assetChoices(
            *mesh->property("mesh"), document().files(), document().project().packages);
        QVERIFY(choices.contains("SilenceOfNight/meshes/guard.obj"));
        for (const QString& choice : choices)
            QVERIFY2(choice.isEmpty() || choice.contains("/meshes/"), qPrintable(choice));
        QStringList materials = kage::studio::ui::assetChoices(
            *mesh->property("material"), document().files(), document().project().packages);
        QVERIFY(materials.size() > 1);
        for (const QString& choice : materials)
            QVERIFY2(choice.isEmpty() || choice.contains("/materials/"), qPrintable(choice));
        // Every choice is in one of the project's packages.
        for (const QString& choice : choices)
            QVERIFY(choice.isEmpty() || document().files().exists(choice.toStdString()));
    }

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

    void openingAnotherSceneFromTheBrowserAsksAboutUnsavedChanges() {
        QVERIFY(document().setProperty("Guard1", "Health", "maxHealth", "11"));
        auto* browser = m_window->projectBrowser();
        QTreeWidgetItem* other = browser->findItem("Reference/scenes/Templates.kscene");
        QVERIFY(other);
        QString asked;
        answerNextMessageBox(QMessageBox::Cancel, &asked);
        browser->activate(other);
        QVERIFY(asked.contains("unsaved changes"));
        QCOMPARE(document().scenePackagePath(), QString("SilenceOfNight/scenes/Village.kscene"));
        answerNextMessageBox(QMessageBox::Discard);
        browser->activate(other);
        QCOMPARE(document().scenePackagePath(), QString("Reference/scenes/Templates.kscene"));
        QVERIFY(!document().isModified());
        QString error;
        QVERIFY2(m_window->openScene("SilenceOfNight/scenes/Village.kscene", &error),
                 qPrintable(error));
        QCOMPARE(readAll(m_sceneFile), m_original); // discarded, never written
    }

    void paletteRunsAnAction() {
        document().setSelection({"Guard2"});
        m_window->showCommandPalette();
        auto* palette = m_window->commandPalette();
        QVERIFY(palette->isVisible());
        QTest::keyClicks(palette->field(), "edit dupl");
        QVERIFY2(palette->matches().value(0).startsWith("Edit › Duplicate"),
                 qPrintable(palette->matches().join("|")));
        QTest::keyClick(palette->field(), Qt::Key_Return);
        QVERIFY(!palette->isVisible());
        QVERIFY(document().contains("Guard3"));
        QCOMPARE(document().selection(), QStringList{"Guard3"});
        // Templates and entities are in it too, found fuzzily.
        m_window->showCommandPalette();
        QTest::keyClicks(palette->field(), "sel hous");
        QCOMPARE(palette->matches().value(0), QString("Select House"));
        QTest::keyClick(palette->field(), Qt::Key_Return);
        QCOMPARE(document().selection(), QStringList{"House"});
        m_window->showCommandPalette();
        palette->field()->setText("House.Transform.position 4 5 6");
        QTest::keyClick(palette->field(), Qt::Key_Return); // a console line
        QCOMPARE(document().valueText("House", "Transform", "position"), QString("4 5 6"));
        QVERIFY(CommandPalette_scoreOrders());
    }

    void recentProjectsAreRemembered() {
        QStringList recent = MainWindow::recentProjects();
        QVERIFY(!recent.isEmpty());
        QVERIFY(recent.front().endsWith("SilenceOfNight.kproject"));
        bool listed = false;
        for (QAction* action : m_window->recentMenu()->actions())
            listed = listed || action->text().contains("SilenceOfNight");
        QVERIFY(listed);
    }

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

private:
    /** Opens the test project in `window`, its recovery question answered by `answer`
     *  (accept, decline or ignore). */
    bool openAnsweringRecovery(MainWindow& window, const char* answer, QString* error) {
        qputenv("KAGE_STUDIO_RECOVERY", answer);
        bool opened = window.openProject(m_project, error);
        qunsetenv("KAGE_STUDIO_RECOVERY");
        return opened;
    }

    static bool CommandPalette_scoreOrders() {
        using kage::studio::ui::CommandPalette;
        return CommandPalette::score("dup", "Edit › Duplicate") >
                   CommandPalette::score("dup", "Edit › Undo Duplicate Guard") &&
               CommandPalette::score("xyz", "Edit › Duplicate") < 0 &&
               CommandPalette::score("sh", "Select House") >
                   CommandPalette::score("sh", "Select Ghost");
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
    kage::studio::viewport::SceneViewport::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    if ((argc == 3 || argc == 4) && QByteArray(argv[1]) == "--crash-session")
        return crashSession(QString::fromLocal8Bit(argv[2]), argc == 4);
    PanelTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "PanelTest.moc"
