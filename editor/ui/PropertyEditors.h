#pragma once

#include "runtime/scene/Registry.h"

#include <QString>
#include <QWidget>

namespace kage::io {
class PackageFileSystem;
}

namespace kage::studio::ui {

/**
 * An editor for one property value, chosen from the property's type (its core::PropertyKind)
 * and description (range, enum values) — never from the component. It shows the value's text
 * in the type's syntax and reports edits as text in that syntax; `merge` is true while a value
 * is being dragged (spin box arrows, wheel), so the edits become one undo step.
 */
class PropertyEditor : public QWidget {
    Q_OBJECT
public:
    using QWidget::QWidget;
    /** Shows a value without reporting an edit. */
    virtual void setValueText(const QString& text) = 0;

Q_SIGNALS:
    void edited(const QString& text, bool merge);
};

/** Makes the editor for `desc` (checkbox, ranged spin boxes, vec3, Euler angles, enum, asset, colour, text). */
PropertyEditor* createPropertyEditor(const scene::PropertyDesc& desc, const scene::PropertyTypeRegistry& types,
                                     const io::PackageFileSystem& files, const std::vector<std::string>& packages,
                                     QWidget* parent);

} // namespace kage::studio::ui
