#pragma once

#include "editor/ui/ComponentForm.h"

#include <QString>
#include <QStringList>
#include <QWidget>

class QCheckBox;
class QLabel;
class QLineEdit;
class QTreeWidget;
class QTreeWidgetItem;

namespace kage::studio::ui {

class PropertyEditor;

/**
 * The template editor: the inheritance tree of the project's templates (a template with several
 * parents appears under each, its parents listed in order), and the chosen template's parents,
 * description, placeability and component values, edited with the same generated editors as the
 * inspector. Each value shows whether the template sets it or inherits it (and from which
 * parent), with a reset. New templates are created at the top or derived from the chosen one.
 * Every edit is an undo step of the document; it reaches every instance that does not override
 * the value (the viewport redraws them), and saving writes the template's canonical file. The
 * component values are a ComponentForm, shared with the inspector.
 */
class TemplateEditor : public QWidget {
    Q_OBJECT
public:
    explicit TemplateEditor(model::Document& document, QWidget* parent = nullptr);

    QTreeWidget* tree() const { return m_tree; }
    QString currentTemplate() const { return m_template; }
    void showTemplate(const QString& templateName);
    /** The editor of `component.property` of the shown template, or null. */
    PropertyEditor* editor(const QString& component, const QString& property) const;
    QString originText(const QString& component, const QString& property) const;
    /** Creates `package/name` with `parents` and shows it; "" with a status message when refused.
     */
    QString createTemplate(const QString& package, const QString& name, const QStringList& parents,
                           bool complete = true);
    QLineEdit* parentsField() const { return m_parents; }

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    void reloadTree();
    void rebuild();
    /** The template's own fields: parents, description, placeable, its instances. */
    void addGeneral(const scene::EntityTemplate& shown);
    /** Rebuilds once control is back in the event loop: a signal of a widget the rebuild deletes
     * may be what asked for it. Accessors flush a pending rebuild. */
    void scheduleRebuild();
    void flushRebuild() const;
    void refresh();
    ComponentForm::PropertyState propertyState(const QString& component,
                                               const QString& property) const;
    /** What the form shows of the template and how an edit reaches it. */
    ComponentForm::Host formHost();
    void askNew(bool derive);

    model::Document& m_document;
    QTreeWidget* m_tree = nullptr;
    ComponentForm* m_form = nullptr;
    QLabel* m_title = nullptr;
    QLineEdit* m_parents = nullptr;
    QLineEdit* m_description = nullptr;
    QCheckBox* m_complete = nullptr;
    QLabel* m_instances = nullptr;
    QString m_template;
    QStringList m_signature;
    bool m_rebuildPending = false;
};

} // namespace kage::studio::ui
