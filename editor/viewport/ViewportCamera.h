#pragma once

#include "editor/viewport/ViewportMath.h"

#include <QPointF>

#include <array>
#include <optional>

class QWidget;
class vtkGenericOpenGLRenderWindow;
class vtkRenderer;

namespace kage::studio::viewport {

/**
 * The scene camera and the mapping between the world and the render widget's points, for the
 * tools and the scene's picking. It installs the VTK interactor style that leaves VTK only the
 * camera moves (middle drag orbits, Alt+left too, Shift+middle pans, the wheel zooms); every
 * other input goes to the viewport's tool controller first.
 */
class ViewportCamera {
public:
    ViewportCamera(QWidget& widget, vtkGenericOpenGLRenderWindow& window, vtkRenderer& renderer);

    vtkRenderer& renderer() const { return m_renderer; }

    /** A world point in widget coordinates, or nullopt behind the camera. */
    std::optional<QPointF> project(glm::dvec3 p) const;
    /** The eye ray through a point of the widget. */
    Ray ray(QPointF at) const;
    /** A widget point in VTK's display coordinates (device pixels, y up). */
    glm::dvec2 toDisplay(QPointF at) const;

    glm::dvec3 eye() const;
    glm::dvec3 focalPoint() const;
    double distance() const;
    double viewAngle() const;

    /** A three-quarter view from the south, looking down on everything in the scene. */
    void placeOverview();
    /** Frames world bounds (xmin, xmax, ...), keeping the view direction. */
    void frame(std::array<double, 6> bounds);
    /** Places the camera exactly, with a 30 degree view angle. */
    void set(glm::dvec3 position, glm::dvec3 focalPoint, glm::dvec3 viewUp);
    /** Fly mode: moves eye and focal point together. */
    void moveBy(glm::dvec3 move);
    /** Fly mode: turns about the view up, then pitches and levels the view up again. */
    void yaw(double degrees);
    void pitchLevelled(double degrees);
    void resetClippingRange();

private:
    double pixelRatio() const;
    int height() const;

    QWidget& m_widget;
    vtkGenericOpenGLRenderWindow& m_window;
    vtkRenderer& m_renderer;
};

} // namespace kage::studio::viewport
