// The inspector with several entities in a real window (xvfb-run): mixed values, one undo step
// for all of them, one vector component edited on each, and buttons that outlive their click.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/Inspector.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/PropertyEditors.h"

#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>
#include <QtTest>

using namespace kage::studio::test;

class InspectorMultiEditTest : public StudioFixture {
    Q_OBJECT

public:
    InspectorMultiEditTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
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
};

KAGE_STUDIO_TEST_MAIN(InspectorMultiEditTest)
#include "InspectorMultiEditTest.moc"
