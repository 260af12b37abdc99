#pragma once

#include "editor/model/Document.h"
#include "editor/ui/ComponentForm.h"

#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

class QLineEdit;
class QPushButton;

namespace kage::studio::ui {

class PropertyEditor;

/**
 * Shows the components of the selected entities and edits their properties, generated from the
 * runtime's descriptions (ComponentType, PropertyDesc) with no per-component code. Each row has
 * a typed editor, where the value comes from (override, the template that wrote it, or the
 * type's default) and a "reset to template" button. With several entities selected it shows the
 * components they share; a property whose values differ is shown as mixed, and an edit sets it
 * on all of them as one undo step. A component's commands are buttons with argument fields; they
 * run through the same path as the console (model::SceneConsole), so what they change is an
 * undoable edit. The view is rebuilt when the selection or an entity's components change, and
 * only refreshed (editors keep focus) when values change. The form itself is a ComponentForm,
 * shared with the template editor.
 */
class Inspector : public QWidget {
    Q_OBJECT
public:
    explicit Inspector(model::Document& document, QWidget* parent = nullptr);

    /** The editor of `component.property` of the shown entities (tests drive it), or null. */
    PropertyEditor* editor(const QString& component, const QString& property) const;
    /** The origin label's text of a row ("override", a template's name, "default", "mixed"). */
    QString originText(const QString& component, const QString& property) const;
    /** The button running `component.command`, and its argument fields (tests drive them). */
    QPushButton* commandButton(const QString& component, const QString& command) const;
    QList<QLineEdit*> commandArguments(const QString& component, const QString& command) const;
    /** The first shown entity; shownEntities() has all of them. */
    QString shownEntity() const { return m_entities.value(0); }
    const QStringList& shownEntities() const { return m_entities; }

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    void rebuild();
    void addHeader();
    /** Rebuilds once control is back in the event loop: the button or field whose signal made
     * the change must outlive it. Accessors flush a pending rebuild. */
    void scheduleRebuild();
    void flushRebuild() const;
    void refresh();
    /** The row of `component.property`: every shown entity's value, the first one's origin. */
    ComponentForm::PropertyState propertyState(const QString& component,
                                               const QString& property) const;
    /** What the form shows of the shown entities and how an edit reaches all of them. */
    ComponentForm::Host formHost();
    QStringList componentSignature() const;
    /** Components every shown entity has (same name and type), in the first one's order. */
    std::vector<model::ComponentInfo> sharedComponents() const;
    void runCommand(const QString& component, const QString& command, const QStringList& arguments);

    model::Document& m_document;
    ComponentForm* m_form = nullptr;
    QStringList m_entities;
    QStringList m_signature;
    bool m_rebuildPending = false;
};

} // namespace kage::studio::ui
