#pragma once

#include "runtime/scene/Registry.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <functional>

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
    /**
     * Shows that the selected entities disagree (several selected): the first value, marked
     * as mixed, with every value in the tooltip. The next setValueText clears the mark.
     */
    virtual void setMixedValues(const QStringList& values);
    bool isMixed() const { return m_mixed; }

protected:
    void clearMixed();

private:
    bool m_mixed = false;

Q_SIGNALS:
    void edited(const QString& text, bool merge);
    /**
     * An edit of mixed values that keeps what differs: one text per value given to the last
     * setMixedValues, in its order (a vector's X edited while the Ys differ sets only X on each).
     */
    void editedEach(const QStringList& texts, bool merge);
};

/** What a reference property's picker offers, asked when it opens (`@Guard1.Health`,
 * `@this.Transform`). */
using ReferenceSource = std::function<QStringList()>;

/**
 * Makes the editor for `desc` (checkbox, ranged spin boxes, vec3, Euler angles, enum, colour,
 * asset path with a picker of the project's package files, reference with a picker of
 * `references()`, text).
 */
PropertyEditor* createPropertyEditor(const scene::PropertyDesc& desc,
                                     const scene::PropertyTypeRegistry& types,
                                     const io::PackageFileSystem& files,
                                     const std::vector<std::string>& packages, QWidget* parent,
                                     ReferenceSource references = {});

/**
 * The package folders an asset property takes, from what its name and description say
 * (`mesh` → meshes, "Material file" → materials, "Sound file" → sounds, ".ssmap" → behaviours,
 * Lua → scripts); empty when it says nothing (every asset folder).
 */
QStringList assetFoldersFor(const scene::PropertyDesc& desc);
/** The files of the project's packages an asset property may name (an empty choice first). */
QStringList assetChoices(const scene::PropertyDesc& desc, const io::PackageFileSystem& files,
                         const std::vector<std::string>& packages);

} // namespace kage::studio::ui
