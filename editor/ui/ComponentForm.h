#pragma once

#include "editor/model/Document.h"
#include "editor/ui/PropertyEditors.h"

#include <QList>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <functional>
#include <vector>

class QGroupBox;
class QFormLayout;
class QLabel;
class QLineEdit;
class QPushButton;
class QToolButton;
class QVBoxLayout;

namespace kage::studio::ui {

/**
 * The form the inspector and the template editor share: a group per component and a row per
 * property, generated from the runtime's descriptions (ComponentType, PropertyDesc) with no
 * per-component code. Each row has a typed editor (createPropertyEditor), a label saying where
 * the value comes from and a reset button. Values that differ between the edited objects are
 * shown as mixed. Where the host wants them, a component's commands are buttons with argument
 * fields, a component that is not from a template has a remove button, and an "Add component"
 * group comes last.
 *
 * The form knows no entity or template: what it reads and writes goes through its Host's
 * callbacks. A host rebuilds it in this order, then refreshes it whenever values change:
 * \code
 * form->clear();                          // may run inside a click of one of its buttons
 * form->addWidget(header);                // the host's own widgets come first
 * form->addComponents(components, host);  // the groups, the add group, a stretch
 * form->refresh();                        // values, origins, resets (editors keep focus)
 * \endcode
 */
class ComponentForm : public QWidget {
    Q_OBJECT
public:
    /** What a property's row shows, as the host reads it. */
    struct PropertyState {
        /** One value per edited object; when they differ the editor shows them as mixed. */
        QStringList values;
        /** Beside the editor (rich text) when the values agree, and its tooltip. */
        QString origin;
        QString originToolTip;
        bool resettable = false;
    };

    /** What the host shows, how it names things and what an edit does. Callbacks left empty
     * leave their part out (no command buttons, no remove buttons, no "Add component"). */
    struct Host {
        /** Object names: each editor is "<editorName>:Component.property"; each group
         * "<groupName>Component" when groupName is not empty. */
        QString editorName;
        QString groupName;
        QString resetToolTip;
        std::function<QString(const model::ComponentInfo&)> title;
        /** What a reference picker offers. */
        ReferenceSource references;
        std::function<PropertyState(const QString& component, const QString& property)> state;
        /** An edit (false with an error: refused, and valueRefused is emitted). */
        std::function<bool(const QString& component, const QString& property, const QString& text,
                           bool merge, QString* error)>
            setValue;
        /** An edit of mixed values that keeps what differs: one text per edited object. */
        std::function<bool(const QString& component, const QString& property,
                           const QStringList& texts, bool merge, QString* error)>
            setValues;
        std::function<void(const QString& component, const QString& property)> reset;
        /** A button on each component that does not come from a template. */
        std::function<bool(const QString& component, QString* error)> removeComponent;
        /** The "Add component" group: a type, a name (default: the type). */
        std::function<bool(const QString& name, const QString& type, QString* error)> addComponent;
        /** A button per command, a field per argument; commandTarget is the entity its tooltip
         * names in the console line it runs as. */
        std::function<void(const QString& component, const QString& command,
                           const QStringList& arguments)>
            runCommand;
        QString commandTarget;
    };

    explicit ComponentForm(const model::Document& document, QWidget* parent = nullptr);

    /** Hides everything shown and deletes it later: this may run inside one of its signals. */
    void clear();
    /** Shows only a greyed hint (word wrap is the host's choice). */
    QLabel* showHint(const QString& text);
    /** Adds a host's own widget (a header, a group of its own fields) below what is shown. */
    void addWidget(QWidget* widget);
    /** Adds a group per component, then the "Add component" group and a stretch. */
    void addComponents(const std::vector<model::ComponentInfo>& components, Host host);
    /** Shows the values the host reads now, without rebuilding (editors keep focus). */
    void refresh();

    /** The editor of `component.property`, or null. */
    PropertyEditor* editor(const QString& component, const QString& property) const;
    /** The origin label's text of a row ("<i>mixed</i>" when the values differ), or "". */
    QString originText(const QString& component, const QString& property) const;
    /** The button running `component.command`, and its argument fields. */
    QPushButton* commandButton(const QString& component, const QString& command) const;
    QList<QLineEdit*> commandArguments(const QString& component, const QString& command) const;

Q_SIGNALS:
    void statusMessage(const QString& message);
    /** An edit was refused with `error`: the host shows it and refreshes (the form shows the
     * value that is really there). */
    void valueRefused(const QString& error);

private:
    struct Row {
        QString component;
        QString property;
        PropertyEditor* editor = nullptr;
        QLabel* origin = nullptr;
        QToolButton* reset = nullptr;
    };
    struct CommandRow {
        QString component;
        QString command;
        QPushButton* button = nullptr;
        QList<QLineEdit*> arguments;
    };
    QGroupBox* addGroup(const model::ComponentInfo& component, QFormLayout*& rows);
    void addPropertyRow(const QString& component, const scene::PropertyDesc& desc, QGroupBox* box,
                        QFormLayout* rows);
    void addCommandRow(const QString& component, const scene::CommandDesc& command, QGroupBox* box,
                       QFormLayout* rows);
    void addAddGroup();
    const Row* findRow(const QString& component, const QString& property) const;
    const CommandRow* findCommand(const QString& component, const QString& command) const;

    const model::Document& m_document;
    QVBoxLayout* m_layout = nullptr;
    Host m_host;
    std::vector<Row> m_rows;
    std::vector<CommandRow> m_commands;
};

} // namespace kage::studio::ui
