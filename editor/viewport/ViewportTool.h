#pragma once

#include "editor/viewport/SceneViewport.h"
#include "editor/viewport/ViewportMath.h"

#include <Qt>

class QKeyEvent;
class QMouseEvent;
class QWheelEvent;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::viewport {

class SceneActors;
class ViewportCamera;

/** What a tool did with an event. */
enum class ToolAnswer {
    Pass,    // not this tool's: the next tool may take it
    Handled, // taken: no other tool and not VTK sees it
    ToVtk,   // VTK's (its box widget's handles): the other tools do not see it
};

/**
 * One of the viewport's tools (TrenchBroom's shape: each tool its own class, a controller that
 * routes input). The ToolController offers each event to its tools in turn until one answers
 * other than Pass; a tool that started a drag on a press gets the moves and the release.
 */
class ViewportTool {
public:
    virtual ~ViewportTool() = default;

    virtual ToolAnswer mousePress(const QMouseEvent&) { return ToolAnswer::Pass; }
    virtual ToolAnswer mouseMove(const QMouseEvent&) { return ToolAnswer::Pass; }
    virtual ToolAnswer mouseRelease(const QMouseEvent&) { return ToolAnswer::Pass; }
    /** True when a key the application would take as a shortcut is this tool's now. */
    virtual bool overridesShortcut(const QKeyEvent&) const { return false; }
    virtual bool keyPress(const QKeyEvent&) { return false; }
    virtual void keyRelease(const QKeyEvent&) {}
    virtual bool wheel(const QWheelEvent&) { return false; }
};

/** The level tools' settings: the gizmo's mode and snapping. */
struct ToolSettings {
    SceneViewport::Tool tool = SceneViewport::Tool::Translate;
    bool snap = false;
    SnapSteps steps;

    /** Snapping for a drag: the toggle, inverted while Ctrl is held. */
    bool snapEnabled(Qt::KeyboardModifiers modifiers) const {
        return snap != bool(modifiers & Qt::ControlModifier);
    }
};

/** What the tools ask of the viewport that hosts them. */
class ToolHost {
public:
    /** Draws at the next event loop turn. */
    virtual void requestRender() = 0;
    /** Gizmo, box widget and waypoint state after an edit. */
    virtual void syncTools() = 0;
    /** Redraws the overlays now (the box widget's live drag). */
    virtual void syncOverlaysNow() = 0;

protected:
    ~ToolHost() = default;
};

/** What every tool works on. */
struct ToolContext {
    model::Document& document;
    SceneActors& scene;
    const ViewportCamera& camera;
    ToolSettings& settings;
    ToolHost& host;
};

} // namespace kage::studio::viewport
