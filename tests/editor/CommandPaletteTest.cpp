// The command palette in a real window (xvfb-run): actions, entities and console lines, found
// fuzzily.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/CommandPalette.h"
#include "editor/ui/MainWindow.h"

#include <QApplication>
#include <QLineEdit>
#include <QtTest>

using namespace kage::studio::test;

class CommandPaletteTest : public StudioFixture {
    Q_OBJECT

public:
    CommandPaletteTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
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

private:
    static bool CommandPalette_scoreOrders() {
        using kage::studio::ui::CommandPalette;
        return CommandPalette::score("dup", "Edit › Duplicate") >
                   CommandPalette::score("dup", "Edit › Undo Duplicate Guard") &&
               CommandPalette::score("xyz", "Edit › Duplicate") < 0 &&
               CommandPalette::score("sh", "Select House") >
                   CommandPalette::score("sh", "Select Ghost");
    }
};

KAGE_STUDIO_TEST_MAIN(CommandPaletteTest)
#include "CommandPaletteTest.moc"
