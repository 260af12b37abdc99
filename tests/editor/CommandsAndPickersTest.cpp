// The inspector's component commands and asset pickers in a real window (xvfb-run): a command
// runs on every selected entity, a picker lists files added later and only its kind of asset.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/Inspector.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/PropertyEditors.h"

#include "runtime/geometry/ObjFormat.h"
#include "runtime/geometry/Primitives.h"

#include <QApplication>
#include <QFile>
#include <QInputDialog>
#include <QPushButton>
#include <QTimer>
#include <QToolButton>
#include <QtTest>

using namespace kage::studio::test;

class CommandsAndPickersTest : public StudioFixture {
    Q_OBJECT

public:
    CommandsAndPickersTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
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
        kage::scene::PropertyDesc desc{};
        desc.name = "shape";
        desc.doc = "a Wavefront .obj file";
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
};

KAGE_STUDIO_TEST_MAIN(CommandsAndPickersTest)
#include "CommandsAndPickersTest.moc"
