#pragma once

#include <QString>
#include <QStringList>
#include <QWidget>

#include <vector>

class QLabel;
class QToolButton;
class QVBoxLayout;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

class PropertyEditor;

/**
 * Shows the components of the current entity and edits their properties, generated from the
 * runtime's descriptions (ComponentType, PropertyDesc) with no per-component code. Each row has
 * a typed editor, where the value comes from (override, the template that wrote it, or the
 * type's default) and a "reset to template" button. Edits become undoable overrides; a
 * component's commands are listed but disabled, since they run on live entities (play in
 * editor). The view is rebuilt when the selection or an entity's components change, and only
 * refreshed (editors keep focus) when values change.
 */
class Inspector : public QWidget {
    Q_OBJECT
public:
    explicit Inspector(model::Document& document, QWidget* parent = nullptr);

    /** The editor of `component.property` of the shown entity (tests drive it), or null. */
    PropertyEditor* editor(const QString& component, const QString& property) const;
    QString shownEntity() const { return m_entity; }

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
    void rebuild();
    void refresh();
    QStringList componentSignature() const;

    model::Document& m_document;
    QWidget* m_content = nullptr;
    QVBoxLayout* m_layout = nullptr;
    QString m_entity;
    QStringList m_signature;
    std::vector<Row> m_rows;
};

} // namespace kage::studio::ui
