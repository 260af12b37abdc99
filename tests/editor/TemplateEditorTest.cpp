// The template editor in a real window (xvfb-run): opened from the project browser, an edit
// reaching the instances and undone, typing that keeps its widgets, derived and new templates.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/Inspector.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/ProjectBrowser.h"
#include "editor/ui/PropertyEditors.h"
#include "editor/ui/TemplateEditor.h"

#include <QApplication>
#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QPointer>
#include <QSignalSpy>
#include <QTreeWidget>
#include <QtTest>

using namespace kage::studio::test;

class TemplateEditorTest : public StudioFixture {
    Q_OBJECT

public:
    TemplateEditorTest() : StudioFixture("KageStudioPanelTest") {}

private:
    static QCheckBox* shownCheckBox(QWidget* parent) {
        for (QCheckBox* box : parent->findChildren<QCheckBox*>())
            if (!box->isHidden()) return box;
        return nullptr;
    }

private Q_SLOTS:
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
};

KAGE_STUDIO_TEST_MAIN(TemplateEditorTest)
#include "TemplateEditorTest.moc"
