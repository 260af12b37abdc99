// Kage Studio in a real window (xvfb-run): open the demo, select, edit in the inspector, save,
// undo back to the same bytes, shortcuts, console, viewport picking.
#include "tests/editor/StudioFixture.h"

#include "editor/ui/ConsoleView.h"
#include "editor/ui/Inspector.h"
#include "editor/ui/LogView.h"
#include "editor/ui/MainWindow.h"
#include "editor/ui/Outliner.h"
#include "editor/ui/PropertyEditors.h"
#include "editor/viewport/SceneViewport.h"

#include <glm/gtc/quaternion.hpp>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSortFilterProxyModel>
#include <QTimer>
#include <QToolButton>
#include <QTreeView>
#include <QtTest>

using kage::studio::ui::MainWindow;
using namespace kage::studio::test;

class MainWindowTest : public StudioFixture {
    Q_OBJECT

public:
    MainWindowTest() : StudioFixture("KageStudioTest") {}

private:
    QDoubleSpinBox* spinOf(const QString& component, const QString& property, int index = 0) {
        return kage::studio::test::spinOf(m_window->inspector()->editor(component, property),
                                          index);
    }
    void shortcut(int key, Qt::KeyboardModifiers modifiers = Qt::NoModifier) {
        QApplication::setActiveWindow(m_window.get());
        // Keys go where a designer's focus would be: the outliner (a line edit keeps Ctrl+Z for
        // itself).
        QWidget* tree = m_window->outliner()->view();
        tree->setFocus();
        QTest::keyClick(tree, Qt::Key(key), modifiers);
        QCoreApplication::processEvents();
    }
    QModelIndex outlinerIndex(const QString& name) {
        QAbstractItemModel* model = m_window->outliner()->view()->model();
        for (int g = 0; g < model->rowCount(); ++g)
            for (int r = 0; r < model->rowCount(model->index(g, 0)); ++r)
                if (model->index(r, 0, model->index(g, 0)).data().toString() == name)
                    return model->index(r, 0, model->index(g, 0));
        return {};
    }

private Q_SLOTS:
    void initTestCase() {
        StudioFixture::initTestCase();
        if (QTest::currentTestFailed()) return;
        QApplication::setActiveWindow(m_window.get());
    }

    void cleanup() {
        StudioFixture::cleanup();
        m_window->outliner()->filter()->clear();
    }

    void opensTheDemo() {
        QCOMPARE(QFileInfo(m_window->document().sceneFile()).canonicalFilePath(),
                 QFileInfo(m_sceneFile).canonicalFilePath());
        QStringList names = m_window->outliner()->visibleEntities();
        QVERIFY(names.contains("priPhysics"));
        QVERIFY(names.contains("Guard1"));
        QCOMPARE(names.size(), int(m_window->document().scene().size()));
        QVERIFY(m_window->windowTitle().contains("Village"));
        QVERIFY(!m_window->isWindowModified());
        QVERIFY(!m_window->playAction()->isEnabled());
        QCOMPARE(m_window->playAction()->toolTip(),
                 QString("Play in editor is not available: the studio cannot run the level yet "
                         "(use kage play)"));
        QTRY_VERIFY(m_window->logView()->shownText().contains("opened SilenceOfNight"));
    }

    void logLevelFilter() {
        auto* log = m_window->logView();
        kage::core::log(kage::core::LogLevel::Warning, "test", "a warning for the filter");
        QTRY_VERIFY(log->shownText().contains("a warning for the filter"));
        log->setMinimumLevel(kage::core::LogLevel::Error);
        QVERIFY(!log->shownText().contains("a warning for the filter"));
        QVERIFY(!log->shownText().contains("opened SilenceOfNight"));
        log->setMinimumLevel(kage::core::LogLevel::Info);
        QVERIFY(log->shownText().contains("a warning for the filter"));
        QVERIFY(log->shownText().contains("opened SilenceOfNight"));
    }

    void outlinerFilterKeepsHeadingsOfMatches() {
        m_window->outliner()->filter()->setText("guard");
        QCOMPARE(m_window->outliner()->visibleEntities(), (QStringList{"Guard1", "Guard2"}));
        auto* proxy = m_window->outliner()->view()->model();
        QCOMPARE(proxy->rowCount(), 1); // the Primary heading has no match and is hidden
        QCOMPARE(proxy->index(0, 0).data().toString(), QString("Entities"));
        m_window->outliner()->filter()->setText("Samurai"); // templates match too
        QCOMPARE(m_window->outliner()->visibleEntities(), (QStringList{"Guard1", "Guard2"}));
    }

    void outlinerSelectionIsSyncedAndMultiple() {
        QTreeView* view = m_window->outliner()->view();
        auto find = [&](const QString& name) {
            QModelIndexList hits =
                view->model()->match(view->model()->index(1, 0), Qt::DisplayRole, name, 1,
                                     Qt::MatchExactly | Qt::MatchRecursive);
            return hits.isEmpty() ? QModelIndex() : hits.front();
        };
        QModelIndex guard1 = find("Guard1"), guard2 = find("Guard2");
        QVERIFY(guard1.isValid() && guard2.isValid());
        QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(guard1).center());
        QCOMPARE(m_window->document().selection(), QStringList{"Guard1"});
        QCOMPARE(m_window->inspector()->shownEntity(), QString("Guard1"));
        QTest::mouseClick(view->viewport(), Qt::LeftButton, Qt::ControlModifier,
                          view->visualRect(guard2).center());
        QCOMPARE(m_window->document().selection(), (QStringList{"Guard1", "Guard2"}));
        m_window->document().setSelection({"House"});
        QModelIndexList rows = view->selectionModel()->selectedRows();
        QCOMPARE(rows.size(), 1);
        QCOMPARE(rows.front().data().toString(), QString("House"));
    }

    void renameInTheOutlinerKeepsNamesUnique() {
        QTreeView* view = m_window->outliner()->view();
        QModelIndex guard1 = view->model()
                                 ->match(view->model()->index(1, 0), Qt::DisplayRole, "Guard1", 1,
                                         Qt::MatchExactly | Qt::MatchRecursive)
                                 .value(0);
        QVERIFY(guard1.isValid());
        view->model()->setData(guard1, "Guard2"); // taken
        QTRY_VERIFY(m_window->outliner()->visibleEntities().contains("Guard1"));
        QVERIFY(m_window->document().contains("Guard1"));
        QCOMPARE(m_window->document().undoStack().count(), 0);
        view->model()->setData(outlinerIndex("Guard1"), "Sentry"); // the tree was rebuilt
        QTRY_VERIFY(m_window->document().contains("Sentry"));
        QVERIFY(m_window->outliner()->visibleEntities().contains("Sentry"));
        QVERIFY(m_window->isWindowModified());
    }

    void inspectorIsGeneratedFromTheDescriptions() {
        m_window->document().setSelection({"Guard1"});
        auto* inspector = m_window->inspector();
        QVERIFY(inspector->findChild<QWidget*>("component:Transform"));
        QVERIFY(inspector->findChild<QWidget*>("component:Health"));
        QCOMPARE(inspector->editor("Transform", "position")->findChildren<QDoubleSpinBox*>().size(),
                 3);
        QCOMPARE(inspector->editor("Transform", "rotation")->findChildren<QDoubleSpinBox*>().size(),
                 3); // Euler
        QCOMPARE(spinOf("Transform", "position", 0)->value(), -6.0);
        QDoubleSpinBox* scale = spinOf("Transform", "scale");
        QCOMPARE(scale->minimum(), 0.0001); // the PropertyDesc's range
        QVERIFY(inspector->editor("Mesh", "visible")->findChild<QCheckBox*>());
        // Guard2 is turned half round (0 0 1 0): its Euler angles give back that rotation.
        m_window->document().setSelection({"Guard2"});
        glm::vec3 degrees(spinOf("Transform", "rotation", 0)->value(),
                          spinOf("Transform", "rotation", 1)->value(),
                          spinOf("Transform", "rotation", 2)->value());
        glm::quat q(glm::radians(degrees));
        QVERIFY(std::abs(glm::dot(q, glm::quat(0, 0, 1, 0))) > 0.9999f);
        QVERIFY(std::abs(degrees.x) + std::abs(degrees.y) + std::abs(degrees.z) > 179.0f);
    }

    void componentCommandsRunLikeConsoleLines() {
        m_window->document().setSelection({"Guard1"});
        QPushButton* takeDamage = nullptr;
        for (QPushButton* button : m_window->inspector()->findChildren<QPushButton*>())
            if (button->text() == "TakeDamage") takeDamage = button;
        QVERIFY(takeDamage);
        QVERIFY(takeDamage->isEnabled());
        QVERIFY(takeDamage->toolTip().contains("Guard1.Health.TakeDamage"));
        QList<QLineEdit*> arguments =
            m_window->inspector()->commandArguments("Health", "TakeDamage");
        QCOMPARE(arguments.size(), 1);
        arguments.front()->setText("30");
        QTest::mouseClick(takeDamage, Qt::LeftButton);
        // What the command changed is an override, one undo step.
        QCOMPARE(m_window->document().valueText("Guard1", "Health", "health"), QString("50"));
        QCOMPARE(m_window->document().undoStack().count(), 1);
        m_window->document().undoStack().undo();
        QCOMPARE(m_window->document().valueText("Guard1", "Health", "health"), QString("80"));
    }

    void closingWithUnsavedChangesAsks() {
        QVERIFY(m_window->document().setProperty("Guard1", "Health", "maxHealth", "99"));
        QString asked;
        auto answer = [&](QMessageBox::StandardButton button) {
            QTimer::singleShot(200, [&asked, button] {
                if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                    asked = box->text();
                    box->button(button)->click();
                }
            });
        };
        answer(QMessageBox::Cancel);
        QVERIFY(!m_window->close()); // cancelled: still open, still modified
        QVERIFY(asked.contains("unsaved changes"));
        QVERIFY(m_window->isVisible() && m_window->isWindowModified());
        QCOMPARE(readAll(m_sceneFile), m_original);
        asked.clear();
        answer(QMessageBox::Discard);
        QVERIFY(m_window->close());
        QVERIFY(!asked.isEmpty());
        QCOMPARE(readAll(m_sceneFile), m_original); // discarded: nothing written
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }

    void inspectorEditIsInTheSavedFile() {
        m_window->document().setSelection({"Guard1"});
        QDoubleSpinBox* maxHealth = spinOf("Health", "maxHealth");
        QVERIFY(maxHealth);
        QLabel* origin = m_window->inspector()
                             ->editor("Health", "maxHealth")
                             ->parentWidget()
                             ->findChildren<QLabel*>()
                             .value(0);
        QVERIFY(origin);
        QCOMPARE(origin->text(), QString("Samurai"));
        QVERIFY(origin->toolTip().contains("SilenceOfNight/Samurai"));
        maxHealth->setFocus();
        maxHealth->selectAll();
        QTest::keyClicks(maxHealth, "123");
        QTest::keyClick(maxHealth, Qt::Key_Return);
        QCOMPARE(m_window->document().valueText("Guard1", "Health", "maxHealth"), QString("123"));
        QVERIFY(origin->text().contains("override"));
        QVERIFY(m_window->isWindowModified());

        shortcut(Qt::Key_S, Qt::ControlModifier);
        QVERIFY(!m_window->isWindowModified());
        QByteArray saved = readAll(m_sceneFile);
        QVERIFY(saved.contains("<component name=\"Health\">\n                <property "
                               "name=\"maxHealth\" value=\"123\"/>"));

        shortcut(Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(spinOf("Health", "maxHealth")->value(), 80.0);
        QVERIFY(m_window->isWindowModified());
        shortcut(Qt::Key_S, Qt::ControlModifier);
        QCOMPARE(readAll(m_sceneFile), m_original); // undo every edit: the same bytes
    }

    void resetToTemplateFromTheInspector() {
        m_window->document().setSelection({"House"});
        QWidget* line = m_window->inspector()->editor("Transform", "position")->parentWidget();
        auto* reset = line->findChild<QToolButton*>();
        QVERIFY(reset && reset->isEnabled());
        QTest::mouseClick(reset, Qt::LeftButton);
        QCOMPARE(m_window->document().valueText("House", "Transform", "position"),
                 QString("0 0 0"));
        QVERIFY(!reset->isEnabled());
    }

    void deleteDuplicateUndoRedoShortcuts() {
        m_window->document().setSelection({"Guard2"});
        shortcut(Qt::Key_D, Qt::ControlModifier);
        QCOMPARE(m_window->document().selection(), QStringList{"Guard3"});
        QVERIFY(m_window->outliner()->visibleEntities().contains("Guard3"));
        shortcut(Qt::Key_Delete);
        QVERIFY(!m_window->document().contains("Guard3"));
        m_window->document().setSelection({"Guard1", "Player"});
        shortcut(Qt::Key_Delete);
        QVERIFY(!m_window->document().contains("Guard1") &&
                !m_window->document().contains("Player"));
        shortcut(Qt::Key_Z, Qt::ControlModifier);
        QVERIFY(m_window->document().contains("Guard1") && m_window->document().contains("Player"));
        shortcut(Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(!m_window->document().contains("Guard1"));
        undoAll();
        QCOMPARE(QByteArray::fromStdString(m_window->document().serialize()), m_original);
        QVERIFY(!m_window->isWindowModified());
    }

    void consoleEditsAreUndoable() {
        auto* console = m_window->console();
        console->input()->setText("Guard2.Health.maxHealth 55");
        QTest::keyClick(console->input(), Qt::Key_Return);
        QCOMPARE(m_window->document().valueText("Guard2", "Health", "maxHealth"), QString("55"));
        console->run("Guard2.Health.maxHealth");
        QVERIFY(console->transcript().endsWith("55"));
        console->run("Guard2.Health.maxHelth 3");
        QVERIFY(console->transcript().contains("did you mean"));
        m_window->document().undoStack().undo();
        QCOMPARE(m_window->document().valueText("Guard2", "Health", "maxHealth"), QString("80"));
    }

    void viewportShowsTheMeshesSharingGeometry() {
        auto* view = m_window->sceneViewport();
        QVERIFY(view);
        QTRY_VERIFY(view->hasRendered());
        QCOMPARE(view->meshActorCount(), 5);  // Ground, House, Player, Guard1, Guard2
        QCOMPARE(view->loadedMeshCount(), 4); // the two guards share guard.obj
        auto centre = view->entityCentre("Guard1");
        QVERIFY(centre);
        QCOMPARE(centre->x(), -6.0f);
        QCOMPARE(centre->y(), 0.9f); // a 1.8 m box standing on the ground
    }

    void clickingAnEntityInTheViewportSelectsIt() {
        auto* view = m_window->sceneViewport();
        QTRY_VERIFY(view->hasRendered());
        auto at = view->entityScreenPosition("Guard1");
        QVERIFY(at);
        QVERIFY(view->renderWidget()->rect().contains(*at));
        QCOMPARE(view->entityAt(*at), QString("Guard1"));
        QTest::mouseClick(view->renderWidget(), Qt::LeftButton, {}, *at);
        QTRY_COMPARE(m_window->document().selection(), QStringList{"Guard1"});
        QCOMPARE(m_window->inspector()->shownEntity(), QString("Guard1"));
        QModelIndexList rows = m_window->outliner()->view()->selectionModel()->selectedRows();
        QCOMPARE(rows.size(), 1);
        QCOMPARE(rows.front().data().toString(), QString("Guard1"));
        QVERIFY(view->isHighlighted("Guard1"));
        QVERIFY(!view->isHighlighted("Guard2"));
        m_window->screenshot().save(
            QDir::current().filePath("studio-selected.png")); // for a human to look at
        // Ctrl+click adds; a click on empty sky clears.
        auto other = view->entityScreenPosition("Guard2");
        QVERIFY(other);
        QTest::mouseClick(view->renderWidget(), Qt::LeftButton, Qt::ControlModifier, *other);
        QTRY_COMPARE(m_window->document().selection(), (QStringList{"Guard1", "Guard2"}));
        QTest::mouseClick(view->renderWidget(), Qt::LeftButton, {}, QPoint(5, 5));
        QTRY_VERIFY(m_window->document().selection().isEmpty());
        QVERIFY(!view->isHighlighted("Guard1"));
    }

    void focusFramesTheSelection() {
        auto* view = m_window->sceneViewport();
        m_window->document().setSelection({"Guard2"});
        shortcut(Qt::Key_F);
        QVector3D focal = view->cameraFocalPoint();
        QVERIFY(std::abs(focal.x() - 6.0f) < 0.01f && std::abs(focal.z()) < 0.01f);
    }

    void inspectorEditsMoveTheActor() {
        auto* view = m_window->sceneViewport();
        m_window->document().setSelection({"Guard1"});
        QDoubleSpinBox* x = spinOf("Transform", "position", 0);
        QVERIFY(x);
        x->setValue(2.5); // as the arrows or the wheel would
        QCOMPARE(m_window->document().valueText("Guard1", "Transform", "position"),
                 QString("2.5 0 0"));
        QCOMPARE(view->entityCentre("Guard1")->x(), 2.5f);
        m_window->document().undoStack().undo();
        QCOMPARE(view->entityCentre("Guard1")->x(), -6.0f);
    }

    void layoutIsRemembered() {
        m_window->document().undoStack().setClean();
        auto* log = m_window->findChild<QDockWidget*>("logDock");
        QVERIFY(log);
        log->setFloating(true);
        m_window->close(); // saves the layout
        MainWindow second;
        auto* restored = second.findChild<QDockWidget*>("logDock");
        QVERIFY(restored->isFloating());
        restored->setFloating(false);
        log->setFloating(false);
        m_window->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_window.get()));
    }
};

KAGE_STUDIO_TEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
