#pragma once

#include <QImage>
#include <QPoint>
#include <QString>
#include <QVector3D>
#include <QWidget>

#include <memory>
#include <optional>

namespace kage::studio::model {
class Document;
}

namespace kage::studio::viewport {

/**
 * The 3D view of the open scene (VTK in a QVTKOpenGLNativeWidget): each entity with a Mesh
 * component shows its mesh (read by runtime/geometry, one vtkPolyData per mesh file shared by
 * every entity using it) placed by its Transform; entities with a Transform but no mesh show a
 * small marker. A ground grid, orbit/pan/zoom (left/middle/wheel), click to select
 * (Ctrl+click adds), the selection highlighted, and edits of the document reflected at once.
 * No VTK type appears in this header.
 */
class SceneViewport : public QWidget {
    Q_OBJECT
public:
    explicit SceneViewport(model::Document& document, QWidget* parent = nullptr);
    ~SceneViewport() override;

    /** The OpenGL format VTK needs; call before the QApplication is made (tests use it). */
    static void setDefaultSurfaceFormat();

    /** The widget VTK draws in (mouse events go there). */
    QWidget* renderWidget() const;
    /** The last rendered frame, read back from the GL framebuffer. */
    QImage grabFrame();
    /** True once a frame with the scene has been drawn. */
    bool hasRendered() const;

    /** Where the centre of an entity's shape is, in renderWidget() coordinates, or nullopt. */
    std::optional<QPoint> entityScreenPosition(const QString& entity) const;
    /** The entity drawn at a point of renderWidget(), or "". */
    QString entityAt(QPoint position) const;
    /** Entities drawn with a mesh (tests). */
    int meshActorCount() const;
    /** Distinct mesh files loaded (shared geometry; tests). */
    int loadedMeshCount() const;
    bool isHighlighted(const QString& entity) const;
    /** World-space centre of an entity's shape (its bounds), or nullopt. */
    std::optional<QVector3D> entityCentre(const QString& entity) const;

    /** Where the camera looks (tests: F frames the selection). */
    QVector3D cameraFocalPoint() const;

public Q_SLOTS:
    void focusSelection();
    void resetCamera();

Q_SIGNALS:
    void frameRendered();

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace kage::studio::viewport
