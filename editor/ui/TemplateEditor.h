#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

class QCheckBox;
class QLabel;
class QLineEdit;
class QToolButton;
class QTreeWidget;
class QTreeWidgetItem;
class QVBoxLayout;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

class PropertyEditor;

/**
 * The template editor: the inheritance tree of the project's templates (a template with several
 * parents appears under each, its parents listed in order), and the chosen template's parents,
 * description, placeability and component values, edited with the same generated editors as the
 * inspector. Each value shows whether the template sets it or inherits it (and from which
 * parent), with a reset. New templates are created at the top or derived from the chosen one.
 * Every edit is an undo step of the document; it reaches every instance that does not override
 * the value (the viewport redraws them), and saving writes the template's canonical file.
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
    struct Row {
        QString component;
        QString property;
        PropertyEditor* editor = nullptr;
        QLabel* origin = nullptr;
        QToolButton* reset = nullptr;
    };
    void reloadTree();
    void rebuild();
    /** Rebuilds once control is back in the event loop: a signal of a widget the rebuild deletes
     * may be what asked for it. Accessors flush a pending rebuild. */
    void scheduleRebuild();
    void flushRebuild() const;
    void refresh();
    void askNew(bool derive);

    model::Document& m_document;
    QTreeWidget* m_tree = nullptr;
    QWidget* m_content = nullptr;
    QVBoxLayout* m_layout = nullptr;
    QLabel* m_title = nullptr;
    QLineEdit* m_parents = nullptr;
    QLineEdit* m_description = nullptr;
    QCheckBox* m_complete = nullptr;
    QLabel* m_instances = nullptr;
    QString m_template;
    QStringList m_signature;
    bool m_rebuildPending = false;
    std::vector<Row> m_rows;
};

} // namespace kage::studio::ui
