#include "editor/ui/ComponentForm.h"

#include "editor/model/Text.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace kage::studio::ui {

ComponentForm::ComponentForm(const model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document), m_layout(new QVBoxLayout(this)) {}

void ComponentForm::clear() {
    m_rows.clear();
    m_commands.clear();
    while (QLayoutItem* item = m_layout->takeAt(0)) {
        if (QWidget* widget = item->widget()) {
            // Later: this may run inside the clicked() of one of its buttons.
            widget->hide();
            widget->deleteLater();
        }
        delete item;
    }
}

QLabel* ComponentForm::showHint(const QString& text) {
    auto* hint = new QLabel(text, this);
    hint->setEnabled(false);
    m_layout->addWidget(hint);
    m_layout->addStretch();
    return hint;
}

void ComponentForm::addWidget(QWidget* widget) {
    m_layout->addWidget(widget);
}

void ComponentForm::addComponents(const std::vector<model::ComponentInfo>& components, Host host) {
    m_host = std::move(host);
    for (const model::ComponentInfo& component : components) {
        QFormLayout* rows = nullptr;
        QGroupBox* box = addGroup(component, rows);
        if (component.type) {
            for (const scene::PropertyDesc& desc : component.type->properties)
                addPropertyRow(component.name, desc, box, rows);
            // Commands: a button per command with a field per argument, run like a console line.
            if (m_host.runCommand)
                for (const scene::CommandDesc& command : component.type->commands)
                    addCommandRow(component.name, command, box, rows);
        }
        m_layout->addWidget(box);
    }
    if (m_host.addComponent) addAddGroup();
    m_layout->addStretch();
}

QGroupBox* ComponentForm::addGroup(const model::ComponentInfo& component, QFormLayout*& rows) {
    auto* box = new QGroupBox(m_host.title(component), this);
    if (!m_host.groupName.isEmpty()) box->setObjectName(m_host.groupName + component.name);
    rows = new QFormLayout(box);
    rows->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    if (!component.type) {
        rows->addRow(new QLabel(tr("Unknown component type `%1`.").arg(component.typeName), box));
        return box;
    }
    box->setToolTip(toQt(component.type->doc));
    if (!component.fromTemplate && m_host.removeComponent) {
        auto* remove = new QPushButton(tr("Remove component"), box);
        QString name = component.name;
        connect(remove, &QPushButton::clicked, this,
                [this, name, removeComponent = m_host.removeComponent] {
                    QString error;
                    if (!removeComponent(name, &error)) Q_EMIT statusMessage(error);
                });
        rows->addRow(remove);
    }
    return box;
}

void ComponentForm::addPropertyRow(const QString& component, const scene::PropertyDesc& desc,
                                   QGroupBox* box, QFormLayout* rows) {
    Row row{component, toQt(desc.name)};
    row.editor =
        createPropertyEditor(desc, m_document.registries().propertyTypes, m_document.files(),
                             m_document.project().packages, box, m_host.references);
    row.editor->setObjectName(
        QStringLiteral("%1:%2.%3").arg(m_host.editorName, row.component, row.property));
    row.origin = new QLabel(box);
    row.origin->setMinimumWidth(70);
    row.reset = new QToolButton(box);
    row.reset->setText(QStringLiteral("↺"));
    row.reset->setToolTip(m_host.resetToolTip);
    auto* line = new QWidget(box);
    auto* h = new QHBoxLayout(line);
    h->setContentsMargins(0, 0, 0, 0);
    h->addWidget(row.editor, 1);
    h->addWidget(row.origin);
    h->addWidget(row.reset);
    auto* label = new QLabel(row.property, box);
    label->setToolTip(QStringLiteral("%1 (%2)").arg(toQt(desc.doc), toQt(desc.type)));
    rows->addRow(label, line);
    // The callbacks are the host's at the time of this build, as the row is.
    QString property = row.property;
    connect(
        row.editor, &PropertyEditor::edited, this,
        [this, component, property, setValue = m_host.setValue](const QString& text, bool merge) {
            QString error;
            if (!setValue(component, property, text, merge, &error)) Q_EMIT valueRefused(error);
        });
    if (m_host.setValues)
        connect(row.editor, &PropertyEditor::editedEach, this,
                [this, component, property, setValues = m_host.setValues](const QStringList& texts,
                                                                          bool merge) {
                    QString error;
                    if (!setValues(component, property, texts, merge, &error))
                        Q_EMIT valueRefused(error);
                });
    connect(row.reset, &QToolButton::clicked, this,
            [component, property, reset = m_host.reset] { reset(component, property); });
    m_rows.push_back(row);
}

void ComponentForm::addCommandRow(const QString& component, const scene::CommandDesc& command,
                                  QGroupBox* box, QFormLayout* rows) {
    CommandRow commandRow;
    commandRow.component = component;
    commandRow.command = toQt(command.name);
    auto* line = new QWidget(box);
    auto* h = new QHBoxLayout(line);
    h->setContentsMargins(0, 0, 0, 0);
    commandRow.button = new QPushButton(commandRow.command, line);
    commandRow.button->setObjectName(
        QStringLiteral("command:%1.%2").arg(component, commandRow.command));
    commandRow.button->setToolTip(
        tr("%1\nRuns as the console line %2.%3.%4%5; what it changes is an undoable edit.")
            .arg(toQt(command.doc), m_host.commandTarget, component, commandRow.command,
                 command.args.empty() ? QString() : tr(" <arguments>")));
    h->addWidget(commandRow.button);
    for (const scene::CommandArg& arg : command.args) {
        auto* field = new QLineEdit(line);
        field->setPlaceholderText(QStringLiteral("%1 (%2)").arg(toQt(arg.name), toQt(arg.type)));
        field->setObjectName(QStringLiteral("argument:%1").arg(toQt(arg.name)));
        h->addWidget(field, 1);
        commandRow.arguments << field;
    }
    auto run = [component, commandName = commandRow.command, fields = commandRow.arguments,
                runCommand = m_host.runCommand] {
        QStringList arguments;
        for (QLineEdit* field : fields)
            arguments << field->text().trimmed();
        runCommand(component, commandName, arguments);
    };
    connect(commandRow.button, &QPushButton::clicked, this, run);
    for (QLineEdit* field : commandRow.arguments)
        connect(field, &QLineEdit::returnPressed, this, run);
    rows->addRow(tr("command"), line);
    m_commands.push_back(commandRow);
}

void ComponentForm::addAddGroup() {
    // Add a component the template does not have.
    auto* add = new QGroupBox(tr("Add component"), this);
    auto* h = new QHBoxLayout(add);
    auto* types = new QComboBox(add);
    for (const scene::ComponentType* type : m_document.registries().componentTypes.all())
        types->addItem(toQt(type->name));
    auto* name = new QLineEdit(add);
    name->setPlaceholderText(tr("name (default: the type)"));
    auto* button = new QPushButton(tr("Add"), add);
    h->addWidget(types, 1);
    h->addWidget(name, 1);
    h->addWidget(button);
    connect(button, &QPushButton::clicked, this,
            [this, types, name, addComponent = m_host.addComponent] {
                QString error;
                QString componentName = name->text().trimmed().isEmpty() ? types->currentText()
                                                                         : name->text().trimmed();
                if (!addComponent(componentName, types->currentText(), &error))
                    Q_EMIT statusMessage(error);
            });
    m_layout->addWidget(add);
}

void ComponentForm::refresh() {
    for (Row& row : m_rows) {
        PropertyState state = m_host.state(row.component, row.property);
        row.reset->setEnabled(state.resettable);
        bool mixed =
            std::any_of(state.values.begin(), state.values.end(),
                        [&](const QString& value) { return value != state.values.front(); });
        if (mixed) {
            row.editor->setMixedValues(state.values);
            row.origin->setText(tr("<i>mixed</i>"));
            row.origin->setToolTip(tr("The selected entities have different values."));
            continue;
        }
        row.editor->setValueText(state.values.value(0));
        row.origin->setText(state.origin);
        row.origin->setToolTip(state.originToolTip);
    }
}

const ComponentForm::Row* ComponentForm::findRow(const QString& component,
                                                 const QString& property) const {
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return &row;
    return nullptr;
}

const ComponentForm::CommandRow* ComponentForm::findCommand(const QString& component,
                                                            const QString& command) const {
    for (const CommandRow& row : m_commands)
        if (row.component == component && row.command == command) return &row;
    return nullptr;
}

PropertyEditor* ComponentForm::editor(const QString& component, const QString& property) const {
    const Row* row = findRow(component, property);
    return row ? row->editor : nullptr;
}

QString ComponentForm::originText(const QString& component, const QString& property) const {
    const Row* row = findRow(component, property);
    return row ? row->origin->text() : QString();
}

QPushButton* ComponentForm::commandButton(const QString& component, const QString& command) const {
    const CommandRow* row = findCommand(component, command);
    return row ? row->button : nullptr;
}

QList<QLineEdit*> ComponentForm::commandArguments(const QString& component,
                                                  const QString& command) const {
    const CommandRow* row = findCommand(component, command);
    return row ? row->arguments : QList<QLineEdit*>();
}

} // namespace kage::studio::ui
