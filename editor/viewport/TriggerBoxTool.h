#pragma once

#include "editor/viewport/ViewportTool.h"

#include <QObject>
#include <QPoint>
#include <QString>

#include <vtkSmartPointer.h>

#include <optional>

class vtkBoxRepresentation;
class vtkBoxWidget2;
class vtkRenderWindowInteractor;
class vtkRenderer;

namespace kage::studio::viewport {

struct Entry;

/**
 * VTK's box widget (vtkBoxWidget2) on the selected trigger volume: drag a face to resize, the
 * centre to move, the box to rotate. The box follows live; the release writes the volume's
 * position, rotation and extents as one undo step, keeping the document's exact values for what
 * the drag did not change. Presses on the widget's handles go to VTK, which drives the widget.
 */
class TriggerBoxTool : public ViewportTool {
public:
    TriggerBoxTool(ToolContext context, vtkRenderWindowInteractor& interactor,
                   vtkRenderer& renderer);
    ~TriggerBoxTool() override;

    ToolAnswer mousePress(const QMouseEvent& event) override;

    /** Shows the widget on `single` when it is a trigger volume, else hides it; true if shown. */
    bool sync(const QString& single);
    bool shown() const;
    /** A face handle (0..5: -x, +x, -y, +y, -z, +z) on screen, while shown. */
    std::optional<QPoint> handlePosition(int face) const;
    /** Stops the widget (before the window goes). */
    void off();

private:
    void place(const Entry& entry);
    model::TriggerBox boxFromWidget() const;
    void moved();
    void released();

    ToolContext m_context;
    vtkSmartPointer<vtkBoxWidget2> m_widget;
    vtkSmartPointer<vtkBoxRepresentation> m_representation;
    QString m_entity;
    QObject m_receiver; // the release's queued call dies with the tool
};

} // namespace kage::studio::viewport
