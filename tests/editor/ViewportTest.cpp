// The viewport's level tools in a real window (xvfb-run): click and box selection, a template
// dropped into the view, the transform gizmo with snapping (one undo step per drag, undo back to
// the same bytes), the trigger volume's box widget, patrol route waypoints, fly mode, icons and
// batching, LOD preview, and an image compared with a baseline (KAGE_UPDATE_BASELINES=1 rewrites
// it).
#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"
#include "editor/viewport/SceneViewport.h"

#include "runtime/engine/Engine.h"
#include "runtime/geometry/LevelOfDetail.h"
#include "runtime/io/Schema.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDropEvent>
#include <QKeyEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QWheelEvent>
#include <QtTest>

#include <glm/gtc/quaternion.hpp>

#include <cmath>

using kage::studio::model::Document;
using kage::studio::viewport::SceneViewport;
namespace model = kage::studio::model;

namespace {

QString demoProject() {
    return QString::fromStdString(kage::io::dataRoot()) + "/projects/SilenceOfNight";
}

glm::vec3 vec3(const QString& text) {
    QStringList parts = text.split(' ', Qt::SkipEmptyParts);
    if (parts.size() != 3) return glm::vec3(NAN);
    return {parts[0].toFloat(), parts[1].toFloat(), parts[2].toFloat()};
}

void mouse(QWidget* widget, QEvent::Type type, QPoint at, Qt::MouseButton button,
           Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = {}) {
    QMouseEvent event(type, QPointF(at), QPointF(widget->mapToGlobal(at)), button, buttons,
                      modifiers);
    QApplication::sendEvent(widget, &event);
}

/** A left-button drag as a hand would make it: press, moves carrying the button, release. */
void drag(QWidget* widget, QPoint from, QPoint to, Qt::KeyboardModifiers modifiers = {},
          int steps = 10) {
    mouse(widget, QEvent::MouseMove, from, Qt::NoButton, Qt::NoButton, modifiers);
    mouse(widget, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, modifiers);
    for (int i = 1; i <= steps; ++i)
        mouse(widget, QEvent::MouseMove, from + (to - from) * i / steps, Qt::NoButton,
              Qt::LeftButton, modifiers);
    mouse(widget, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton, modifiers);
    QCoreApplication::processEvents();
}

void click(QWidget* widget, QPoint at, Qt::KeyboardModifiers modifiers = {}) {
    mouse(widget, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton, modifiers);
    mouse(widget, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton, modifiers);
    QCoreApplication::processEvents();
}

} // namespace

class ViewportTest : public QObject {
    Q_OBJECT

private:
    Document m_document{kage::engine::registerBuiltinModules};
    std::unique_ptr<SceneViewport> m_view;
    std::string m_original;

    QWidget* view() { return m_view->renderWidget(); }
    /** Undoes every step on the stack (the test then compares with the file's bytes). */
    void undoAll() {
        while (m_document.undoStack().canUndo())
            m_document.undoStack().undo();
    }
    QPoint screen(float x, float y, float z) {
        auto p = m_view->worldToScreen(QVector3D(x, y, z));
        return p ? *p : QPoint(-1, -1);
    }
    /** A fixed view of the village from the south, high up. */
    void fixedCamera() {
        m_view->setCamera({0, 30, 34}, {0, 0, 3});
        QCoreApplication::processEvents();
    }

private Q_SLOTS:
    void initTestCase() {
        QString error;
        QVERIFY2(m_document.openProject(demoProject(), {}, &error), qPrintable(error));
        m_view = std::make_unique<SceneViewport>(m_document);
        m_view->setFixedSize(800, 600); // a fixed frame size: deterministic images and positions
        m_view->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_view.get()));
        QTRY_VERIFY(m_view->hasRendered());
    }

    void init() {
        // Every test starts from the file as it is on disk, with nothing selected and a fixed view.
        QString error;
        QVERIFY2(m_document.openProject(demoProject(), {}, &error), qPrintable(error));
        m_original = m_document.serialize();
        m_view->setTool(SceneViewport::Tool::Translate);
        m_view->setSnapping(false);
        m_view->setGridStep(0.5);
        m_view->setAngleStep(15);
        fixedCamera();
        QApplication::setActiveWindow(
            m_view.get()); // shortcuts need an active window (no window manager)
        view()->setFocus();
    }

    void clickAndBoxSelection() {
        // After entities are deleted and restored (new actors) picking still finds them.
        QVERIFY(m_document.removeEntities({"Guard1", "Player"}));
        m_document.undoStack().undo();
        auto at = m_view->entityScreenPosition("Guard1");
        QVERIFY(at && view()->rect().contains(*at));
        QCOMPARE(m_view->entityAt(*at), QString("Guard1"));
        click(view(), *at);
        QCOMPARE(m_document.selection(), QStringList{"Guard1"});
        QVERIFY(m_view->isHighlighted("Guard1"));
        // Shift+click adds, and again removes.
        auto other = m_view->entityScreenPosition("Guard2");
        click(view(), *other, Qt::ShiftModifier);
        QCOMPARE(m_document.selection(), (QStringList{"Guard1", "Guard2"}));
        click(view(), *other, Qt::ShiftModifier);
        QCOMPARE(m_document.selection(), QStringList{"Guard1"});
        // A click on empty sky clears; a drag draws a box around both guards.
        click(view(), QPoint(4, 4));
        QVERIFY(m_document.selection().isEmpty());
        QRect box = QRect(*at, *other).normalized().adjusted(-25, -25, 25, 25);
        drag(view(), box.topLeft(), box.bottomRight());
        QStringList selected = m_document.selection();
        QVERIFY2(selected.contains("Guard1") && selected.contains("Guard2"),
                 qPrintable(selected.join(',')));
        QVERIFY(!selected.contains("House") && !selected.contains("Start") &&
                !selected.contains("Player"));
        // Icons are picked too.
        QCOMPARE(m_view->iconKind("Start"), QString("playerStart"));
        QCOMPARE(m_view->iconKind("Moon"), QString("light"));
        click(view(), *m_view->entityScreenPosition("Start"));
        QCOMPARE(m_document.selection(), QStringList{"Start"});
    }

    /** A template dragged in as the asset browser does: enter, move, drop. Returns whether it was
     * taken. */
    bool dropTemplate(QPoint at, const QByteArray& templateName) {
        QMimeData mime;
        mime.setData(kage::studio::viewport::kTemplateMimeType, templateName);
        QDragEnterEvent enter(at, Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(m_view.get(), &enter);
        if (!enter.isAccepted()) return false;
        QDragMoveEvent move(at, Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(m_view.get(), &move);
        QDropEvent drop(QPointF(at), Qt::CopyAction, &mime, Qt::LeftButton, {});
        QApplication::sendEvent(m_view.get(), &drop);
        return drop.isAccepted();
    }

    void droppedTemplateIsPlacedWhereItLands() {
        int steps = m_document.undoStack().count();
        QVERIFY(dropTemplate(screen(3, 0, 4), "Base/Sound"));
        QVERIFY(m_document.contains("Sound"));
        QCOMPARE(m_document.selection(), QStringList{"Sound"});
        QCOMPARE(m_document.undoStack().count(), steps + 1); // create + position: one step
        glm::vec3 p = vec3(m_document.valueText("Sound", "Transform", "position"));
        QVERIFY2(std::abs(p.x - 3) < 0.15f && std::abs(p.z - 4) < 0.15f && std::abs(p.y) < 0.3f,
                 qPrintable(m_document.valueText("Sound", "Transform", "position")));
        QCOMPARE(m_view->iconKind("Sound"), QString("sound"));
        // Dropped onto the house it lands on the house, not the ground under it.
        QVERIFY(dropTemplate(*m_view->entityScreenPosition("House"), "Base/Sound"));
        glm::vec3 q = vec3(m_document.valueText("Sound2", "Transform", "position"));
        QVERIFY2(q.y > 0.5f, qPrintable(m_document.valueText("Sound2", "Transform", "position")));
        // A template that is only a parent is refused; so is an unknown one.
        QVERIFY(!dropTemplate(screen(3, 0, 4), "Base/Guard"));
        QVERIFY(!dropTemplate(screen(3, 0, 4), "Base/NoSuchThing"));
        QCOMPARE(m_document.undoStack().count(), steps + 2);
        m_document.undoStack().undo();
        m_document.undoStack().undo();
        QVERIFY(!m_document.contains("Sound"));
        QCOMPARE(m_document.serialize(), m_original);
    }

    void gizmoDragIsOneUndoStep() {
        m_document.setSelection({"Guard1"});
        QCoreApplication::processEvents();
        auto handle = m_view->gizmoHandlePosition(SceneViewport::Axis::X);
        QVERIFY(handle);
        int steps = m_document.undoStack().count();
        drag(view(), *handle, *handle + QPoint(90, 0), {}, 12);
        glm::vec3 p = vec3(m_document.valueText("Guard1", "Transform", "position"));
        QVERIFY2(p.x > -5.0f, qPrintable(m_document.valueText("Guard1", "Transform", "position")));
        QCOMPARE(p.y, 0.0f);
        QCOMPARE(p.z, 0.0f);
        QCOMPARE(m_document.undoStack().count(), steps + 1);
        QVERIFY(std::abs(m_view->entityCentre("Guard1")->x() - p.x) < 1e-4f);
        m_document.undoStack().undo();
        QCOMPARE(m_document.serialize(), m_original);
        QCOMPARE(m_view->entityCentre("Guard1")->x(), -6.0f);

        // Snapping off, Ctrl held: snapped to the grid step.
        m_view->setGridStep(1.0);
        handle = m_view->gizmoHandlePosition(SceneViewport::Axis::X);
        drag(view(), *handle, *handle + QPoint(77, 0), Qt::ControlModifier, 12);
        p = vec3(m_document.valueText("Guard1", "Transform", "position"));
        QVERIFY2(p.x > -6.0f && std::abs(p.x - std::round(p.x)) < 1e-5f,
                 qPrintable(m_document.valueText("Guard1", "Transform", "position")));

        // Rotate about y with 15 degree snapping.
        m_view->setSnapping(true);
        QTest::keyClick(view(), Qt::Key_E); // the rotate tool's shortcut
        QCOMPARE(m_view->tool(), SceneViewport::Tool::Rotate);
        handle = m_view->gizmoHandlePosition(SceneViewport::Axis::Y);
        QVERIFY(handle);
        drag(view(), *handle, *handle + QPoint(60, -10), {}, 12);
        QStringList q = m_document.valueText("Guard1", "Transform", "rotation").split(' ');
        QCOMPARE(q.size(), 4);
        double angle = glm::degrees(2 * std::acos(std::clamp(std::abs(q[0].toDouble()), 0.0, 1.0)));
        QVERIFY2(angle > 1 && std::abs(angle / 15 - std::round(angle / 15)) < 1e-3,
                 qPrintable(m_document.valueText("Guard1", "Transform", "rotation")));
        QVERIFY(std::abs(q[1].toDouble()) < 1e-5 &&
                std::abs(q[3].toDouble()) < 1e-5); // about y only

        // Scale along y.
        m_view->setTool(SceneViewport::Tool::Scale);
        handle = m_view->gizmoHandlePosition(SceneViewport::Axis::Y);
        drag(view(), *handle, *handle + QPoint(0, -60), {}, 12);
        glm::vec3 s = vec3(m_document.valueText("Guard1", "Transform", "scale"));
        QVERIFY2(s.y > 1.05f && s.x == 1.0f && s.z == 1.0f,
                 qPrintable(m_document.valueText("Guard1", "Transform", "scale")));

        // Every drag undone: the same bytes as the file.
        undoAll();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void triggerVolumeIsResizedWithTheBoxWidget() {
        QString name = model::placeTemplate(m_document, "Base/TriggerBox", glm::vec3(0, 1, 6));
        QCOMPARE(name, QString("TriggerBox"));
        QCoreApplication::processEvents();
        QVERIFY(m_view->boxWidgetShown());
        auto handle = m_view->triggerHandlePosition(1); // +x face
        QVERIFY(handle);
        QPoint target = screen(3.5f, 1, 6);
        int steps = m_document.undoStack().count();
        drag(view(), *handle, target, {}, 12);
        QTRY_COMPARE(m_document.undoStack().count(), steps + 1); // the whole drag: one step
        glm::vec3 extents = vec3(m_document.valueText(name, "Trigger", "extents"));
        glm::vec3 position = vec3(m_document.valueText(name, "Transform", "position"));
        QVERIFY2(extents.x > 1.5f && std::abs(extents.y - 1) < 1e-3f &&
                     std::abs(extents.z - 1) < 1e-3f,
                 qPrintable(m_document.valueText(name, "Trigger", "extents")));
        // A face moves alone: the opposite face stays at x = -1.
        QVERIFY2(std::abs(position.x - extents.x - -1.0f) < 0.05f,
                 qPrintable(m_document.valueText(name, "Transform", "position")));
        // Pressing and releasing the widget without moving it is no edit: no undo step, and
        // the document does not become modified.
        auto unchanged = model::triggerBox(m_document, name);
        QVERIFY(unchanged);
        int before = m_document.undoStack().count();
        QVERIFY(model::setTriggerBox(m_document, name, *unchanged, {}));
        QCOMPARE(m_document.undoStack().count(), before);
        // Its properties: who sets it off, commands, footstep surface, all editable in the
        // document.
        QVERIFY(m_document.setProperty(name, "Trigger", "filter", "guards"));
        QVERIFY(m_document.setProperty(name, "Trigger", "footstepSurface", "gravel"));
        QVERIFY(m_document.setProperty(name, "Trigger", "onEnter", "Guard1.Health.health = 10"));
        // Clicking the box selects it.
        m_document.setSelection({});
        QCoreApplication::processEvents();
        QCOMPARE(m_view->entityAt(screen(position.x, 2.0f, 6)), name);
        undoAll();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void toolsWriteOnlyWhatTheyChange() {
        // Values as a file may spell them: a rotation not of unit length, a scale not canonical.
        kage::scene::SceneEntity raw = *m_document.entity("Guard1");
        raw.setOverride("Transform", "rotation", "0.9962 -0.0872 0 0");
        raw.setOverride("Transform", "scale", "1.0 1 1");
        QVERIFY(m_document.editEntity("Guard1", raw, "as in the file"));
        m_document.undoStack().setClean();
        m_document.setSelection({"Guard1"});
        QCoreApplication::processEvents();
        // A translate drag writes the position, and leaves the rotation and scale as they were.
        auto handle = m_view->gizmoHandlePosition(SceneViewport::Axis::X);
        QVERIFY(handle);
        drag(view(), *handle, *handle + QPoint(90, 0), {}, 12);
        glm::vec3 p = vec3(m_document.valueText("Guard1", "Transform", "position"));
        QVERIFY2(p.x > -5.0f, qPrintable(m_document.valueText("Guard1", "Transform", "position")));
        QString saved = QString::fromStdString(m_document.serialize());
        QVERIFY2(saved.contains(R"(<property name="rotation" value="0.9962 -0.0872 0 0"/>)"),
                 qPrintable(m_document.valueText("Guard1", "Transform", "rotation")));
        QVERIFY2(saved.contains(R"(<property name="scale" value="1.0 1 1"/>)"),
                 qPrintable(m_document.valueText("Guard1", "Transform", "scale")));
        // Nothing else became an override (the position already was one).
        QCOMPARE(m_document.entity("Guard1")->overrides.size(), raw.overrides.size());

        // A trigger volume spelled so too: pressing and releasing the box widget without moving
        // it is no edit (no undo step, the document stays unmodified).
        QString box = model::placeTemplate(m_document, "Base/TriggerBox", glm::vec3(0, 1, 6));
        raw = *m_document.entity(box);
        raw.setOverride("Transform", "position", "0.0 1 6.00");
        raw.setOverride("Transform", "rotation", "0.9962 0 -0.0872 0");
        raw.setOverride("Trigger", "extents", "1.50 1 1.0");
        QVERIFY(m_document.editEntity(box, raw, "as in the file"));
        m_document.undoStack().setClean();
        QCoreApplication::processEvents();
        QVERIFY(m_view->boxWidgetShown());
        std::string before = m_document.serialize();
        int steps = m_document.undoStack().count();
        for (int face : {1, 4}) {
            auto at = m_view->triggerHandlePosition(face);
            QVERIFY(at);
            mouse(view(), QEvent::MouseMove, *at, Qt::NoButton, Qt::NoButton);
            click(view(), *at);
            QTest::qWait(20); // the widget's release is handled at the next event loop turn
        }
        QCOMPARE(m_document.undoStack().count(), steps);
        QVERIFY(!m_document.isModified());
        QCOMPARE(m_document.serialize(), before);
        // The same handle dragged is an edit (the press above did reach the widget).
        auto at = m_view->triggerHandlePosition(1);
        drag(view(), *at, *at + QPoint(40, 0), {}, 8);
        QTRY_COMPARE(m_document.undoStack().count(), steps + 1);
        undoAll();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void deleteIsTheEntitysOnceThePickedWaypointIsGone() {
        QString route = model::placeTemplate(m_document, "Base/PatrolRoute", glm::vec3(0, 0, 4));
        QCOMPARE(route, QString("PatrolRoute"));
        QCoreApplication::processEvents();
        // The main window's Delete (remove the selected entities) is a shortcut of the window.
        QAction remove("Delete");
        remove.setShortcut(QKeySequence(Qt::Key_Delete));
        m_view->addAction(&remove);
        int removals = 0;
        connect(&remove, &QAction::triggered, this, [&] { ++removals; });
        auto count = [&] { return int(model::waypoints(m_document, route, "Route").size()); };
        click(view(), screen(-4, 0, 4), Qt::ControlModifier);
        click(view(), screen(4, 0, 4), Qt::ControlModifier);
        QCOMPARE(count(), 2);
        QCOMPARE(m_view->selectedWaypoint(), 1);
        // Ctrl+Z takes the picked waypoint away: the pick goes with it, and Del is the window's.
        m_document.undoStack().undo();
        QCOMPARE(count(), 1);
        QCOMPARE(m_view->selectedWaypoint(), -1);
        QTest::keyClick(view(), Qt::Key_Delete);
        QCOMPARE(removals, 1);
        QCOMPARE(count(), 1);
        // Picked again, Del is the waypoint's.
        auto first = m_view->waypointPosition(route, 0);
        QVERIFY(first);
        click(view(), *first);
        QCOMPARE(m_view->selectedWaypoint(), 0);
        QTest::keyClick(view(), Qt::Key_Delete);
        QCOMPARE(count(), 0);
        QCOMPARE(removals, 1);
        m_view->removeAction(&remove);
        undoAll();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void waypointsAreAddedInsertedMovedAndDeleted() {
        QString route = model::placeTemplate(m_document, "Base/PatrolRoute", glm::vec3(0, 0, 4));
        QCOMPARE(route, QString("PatrolRoute"));
        QCoreApplication::processEvents();
        auto list = [&] { return model::waypoints(m_document, route, "Route"); };
        int steps = m_document.undoStack().count();
        click(view(), screen(-4, 0, 4), Qt::ControlModifier);
        click(view(), screen(4, 0, 4), Qt::ControlModifier);
        click(view(), screen(4, 0, 9), Qt::ControlModifier);
        QCOMPARE(int(list().size()), 3);
        QCOMPARE(m_document.undoStack().count(), steps + 3);
        QVERIFY(std::abs(list()[0].position.x + 4) < 0.2f &&
                std::abs(list()[2].position.z - 9) < 0.2f);
        // Ctrl+click on the first segment inserts between its ends.
        click(view(), screen(0, list()[0].position.y, 4), Qt::ControlModifier);
        QCOMPARE(int(list().size()), 4);
        QVERIFY2(std::abs(list()[1].position.x) < 0.2f,
                 qPrintable(QString::number(list()[1].position.x)));
        QCOMPARE(m_view->selectedWaypoint(), 1);
        // Drag the last one: one undo step for the whole drag.
        auto last = m_view->waypointPosition(route, 3);
        QVERIFY(last);
        steps = m_document.undoStack().count();
        drag(view(), *last, screen(7, list()[3].position.y, 11), {}, 12);
        QCOMPARE(m_document.undoStack().count(), steps + 1);
        QVERIFY2(std::abs(list()[3].position.x - 7) < 0.2f &&
                     std::abs(list()[3].position.z - 11) < 0.2f,
                 qPrintable(QString("%1 %2").arg(list()[3].position.x).arg(list()[3].position.z)));
        QCOMPARE(m_view->selectedWaypoint(), 3);
        // Del deletes the selected waypoint (not the route).
        QTest::keyClick(view(), Qt::Key_Delete);
        QCOMPARE(int(list().size()), 3);
        QVERIFY(m_document.contains(route));
        // Saved as <waypoint> children of the component.
        QVERIFY(QString::fromStdString(m_document.serialize()).contains("<waypoint position=\"-4"));
        // The route types and a guard walking the route.
        QVERIFY(m_document.setProperty(route, "Route", "routeType", "oscillating"));
        QCOMPARE(model::routeType(m_document, route, "Route"), kage::ai::RouteType::Oscillating);
        QVERIFY(m_document.setProperty(route, "Route", "routeType", "static"));
        QCOMPARE(model::routeType(m_document, route, "Route"), kage::ai::RouteType::Static);
        QVERIFY(m_document.addComponent("Guard1", "Patrol", "PatrolRoute"));
        QCOMPARE(model::routesOfGuard(m_document, "Guard1"), QStringList{"Guard1"});
        undoAll();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void flyModeMovesTheCamera() {
        QPoint centre = view()->rect().center();
        QVector3D before = m_view->cameraPosition();
        QVector3D forward = (m_view->cameraFocalPoint() - before).normalized();
        mouse(view(), QEvent::MouseButtonPress, centre, Qt::RightButton, Qt::RightButton);
        QVERIFY(m_view->isFlying());
        double speed = m_view->flySpeed();
        QWheelEvent wheel(QPointF(centre), QPointF(view()->mapToGlobal(centre)), QPoint(),
                          QPoint(0, 120), Qt::RightButton, {}, Qt::NoScrollPhase, false);
        QApplication::sendEvent(view(), &wheel);
        QVERIFY(m_view->flySpeed() > speed);
        QTest::keyPress(view(), Qt::Key_W);
        QTest::qWait(300);
        QTest::keyRelease(view(), Qt::Key_W);
        mouse(view(), QEvent::MouseButtonRelease, centre, Qt::RightButton, Qt::NoButton);
        QVERIFY(!m_view->isFlying());
        QVector3D moved = m_view->cameraPosition() - before;
        QVERIFY2(QVector3D::dotProduct(moved, forward) > 0.3f,
                 qPrintable(QString::number(moved.length())));
        QCOMPARE(m_view->tool(), SceneViewport::Tool::Translate); // W moved, it did not pick a tool
    }

    void markersAndIconsAreBatched() {
        int props = m_view->propCount();
        int meshes = m_view->meshActorCount();
        m_document.undoStack().beginMacro("many");
        for (int i = 0; i < 300; ++i) {
            QString name = m_document.createEntity(i % 2 ? "Base/Light" : "Base/Sound");
            QVERIFY(!name.isEmpty());
        }
        m_document.undoStack().endMacro();
        QCoreApplication::processEvents();
        QCOMPARE(m_view->meshActorCount(), meshes);
        QCOMPARE(m_view->propCount(), props); // no actor per marker or icon
        m_document.undoStack().undo();
        QCOMPARE(m_document.serialize(), m_original);
    }

    void lodPreviewColoursByLevel() {
        QVERIFY(m_document.setProperty("House", "Mesh", "lod1Mesh", "Base/meshes/unit_box.obj"));
        QVERIFY(m_document.setProperty("House", "Mesh", "lod1Distance", "30"));
        QCOMPARE(model::lodLevel(m_document, "House", 50), 1);
        QCOMPARE(model::lodLevel(m_document, "House", 10), 0);
        QCOMPARE(model::lodLevel(m_document, "Start", 10), -1);
        m_view->setLodPreview(50.0);
        QCOMPARE(m_view->previewLodLevel("House"), 1);
        QCOMPARE(m_view->previewLodLevel("Guard1"), 0); // no lower levels
        m_view->setLodPreview(10.0);
        QCOMPARE(m_view->previewLodLevel("House"), 0);
        // The level the runtime draws (Renderer::submitScene): only levels contiguous from lod1
        // count, walked in order (geometry::selectLevelOfDetail). lod2 without lod1 is never drawn.
        QVERIFY(m_document.setProperty("House", "Mesh", "lod1Mesh", ""));
        QVERIFY(m_document.setProperty("House", "Mesh", "lod2Mesh", "Base/meshes/unit_box.obj"));
        QVERIFY(m_document.setProperty("House", "Mesh", "lod2Distance", "40"));
        QCOMPARE(model::lodLevel(m_document, "House", 100), 0);
        m_view->setLodPreview(100.0);
        QCOMPARE(m_view->previewLodLevel("House"), 0);
        // Distances out of order: lod2's 30 m counts only once lod1's 50 m is reached.
        QVERIFY(m_document.setProperty("House", "Mesh", "lod1Mesh", "Base/meshes/unit_box.obj"));
        QVERIFY(m_document.setProperty("House", "Mesh", "lod1Distance", "50"));
        QVERIFY(m_document.setProperty("House", "Mesh", "lod2Distance", "30"));
        QCOMPARE(model::lodLevel(m_document, "House", 35), 0);
        QCOMPARE(model::lodLevel(m_document, "House", 60), 2);
        m_view->setLodPreview(35.0);
        QCOMPARE(m_view->previewLodLevel("House"), 0);
        m_view->setLodPreview(60.0);
        QCOMPARE(m_view->previewLodLevel("House"), 2);
        for (float d = 0; d <= 120; d += 2.5f)
            QCOMPARE(model::lodLevel(m_document, "House", d),
                     kage::geometry::selectLevelOfDetail(d, 0, {50, 30, 60}, 2, 0.1f));
        m_view->setLodPreview(std::nullopt);
        QCOMPARE(m_view->previewLodLevel("House"), -1);
    }

    void toolActionsAreExposed() {
        QList<QAction*> actions = m_view->toolActions();
        QVERIFY(actions.size() >= 3);
        QCOMPARE(actions[0]->shortcut(), QKeySequence("W"));
        QCOMPARE(actions[1]->shortcut(), QKeySequence("E"));
        QCOMPARE(actions[2]->shortcut(), QKeySequence("R"));
        m_document.setSelection({"Guard2"});
        view()->setFocus();
        QTest::keyClick(view(), Qt::Key_R);
        QCOMPARE(m_view->tool(), SceneViewport::Tool::Scale);
        QTest::keyClick(view(), Qt::Key_W);
        QCOMPARE(m_view->tool(), SceneViewport::Tool::Translate);
        m_view->setPerceptionOverlays(false);
        QVERIFY(!m_view->perceptionOverlays());
        m_view->setPerceptionOverlays(true);
    }

    void imageMatchesTheBaseline() {
        // The level tools in one picture: a trigger volume, a circular route, the guards' overlays.
        QString box = model::placeTemplate(m_document, "Base/TriggerBox", glm::vec3(8, 1, 8));
        QString route = model::placeTemplate(m_document, "Base/PatrolRoute", glm::vec3(-8, 0, 8));
        std::vector<kage::ai::Waypoint> points(4);
        points[0].position = {-10, 0, 6};
        points[1].position = {-6, 0, 6};
        points[2].position = {-6, 0, 10};
        points[3].position = {-10, 0, 10};
        QVERIFY(model::setWaypoints(m_document, route, "Route", points, "route"));
        m_document.setSelection({});
        fixedCamera();
        QImage image = m_view->grabFrame().convertToFormat(QImage::Format_RGB32);
        QCOMPARE(image.size(), QSize(800, 600));
        QString file = QStringLiteral(KAGE_BASELINE_DIR "/viewport_village.png");
        image.save(QDir::current().filePath("viewport_village.png")); // for a human to look at
        if (qEnvironmentVariableIntValue("KAGE_UPDATE_BASELINES") == 1) {
            QVERIFY(image.save(file));
            qInfo("baseline rewritten: %s", qPrintable(file));
            return;
        }
        QImage baseline(file);
        QVERIFY2(!baseline.isNull(),
                 qPrintable("no baseline " + file + " (run with KAGE_UPDATE_BASELINES=1)"));
        baseline = baseline.convertToFormat(QImage::Format_RGB32);
        QCOMPARE(baseline.size(), image.size());
        // Tolerance: llvmpipe versions may round differently at edges; a changed scene moves far
        // more.
        int differing = 0;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                QRgb a = image.pixel(x, y), b = baseline.pixel(x, y);
                int d = std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                                  std::abs(qBlue(a) - qBlue(b))});
                differing += d > 48 ? 1 : 0;
            }
        double fraction = double(differing) / (image.width() * image.height());
        QVERIFY2(
            fraction < 0.01,
            qPrintable(QString("%1% of the pixels differ from %2").arg(fraction * 100).arg(file)));
        // And a different view really differs (the comparison can fail).
        m_view->setCamera({30, 20, 0}, {0, 0, 0});
        QImage other = m_view->grabFrame().convertToFormat(QImage::Format_RGB32);
        int changed = 0;
        for (int y = 0; y < other.height(); y += 2)
            for (int x = 0; x < other.width(); x += 2)
                changed += other.pixel(x, y) != baseline.pixel(x, y) ? 1 : 0;
        QVERIFY(changed > other.width() * other.height() / 4 / 20);
        Q_UNUSED(box);
    }

    void cleanupTestCase() { m_view.reset(); }
};

int main(int argc, char** argv) {
    SceneViewport::setDefaultSurfaceFormat();
    QApplication app(argc, argv);
    ViewportTest test;
    return QTest::qExec(&test, argc, argv);
}
#include "ViewportTest.moc"
