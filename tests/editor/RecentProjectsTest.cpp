// Recent projects in a real window (xvfb-run): the opened project is remembered and in the menu.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/MainWindow.h"

#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QtTest>

using kage::studio::ui::MainWindow;
using namespace kage::studio::test;

class RecentProjectsTest : public StudioFixture {
    Q_OBJECT

public:
    RecentProjectsTest() : StudioFixture("KageStudioPanelTest") {}

private Q_SLOTS:
    void recentProjectsAreRemembered() {
        QStringList recent = MainWindow::recentProjects();
        QVERIFY(!recent.isEmpty());
        QVERIFY(recent.front().endsWith("SilenceOfNight.kproject"));
        bool listed = false;
        for (QAction* action : m_window->recentMenu()->actions())
            listed = listed || action->text().contains("SilenceOfNight");
        QVERIFY(listed);
    }
};

KAGE_STUDIO_TEST_MAIN(RecentProjectsTest)
#include "RecentProjectsTest.moc"
