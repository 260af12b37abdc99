#include "editor/ui/Inspector.h"

#include "editor/model/Document.h"
#include "editor/model/SceneConsole.h"
#include "editor/ui/PropertyEditors.h"

#include "runtime/core/Log.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace kage::studio::ui {

namespace {
QString qs(const std::string& text) {
    return QString::fromStdString(text);
}
} // namespace

Inspector::Inspector(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    outer->addWidget(scroll);
    m_content = new QWidget(scroll);
    m_layout = new QVBoxLayout(m_content);
    scroll->setWidget(m_content);

    connect(&m_document, &model::Document::selectionChanged, this, &Inspector::rebuild);
    connect(&m_document, &model::Document::opened, this, &Inspector::rebuild);
    connect(&m_document, &model::Document::entitiesChanged, this, [this] {
        if (m_document.selection() != m_entities) scheduleRebuild();
    });
    connect(&m_document, &model::Document::entityChanged, this, [this](const QString& name) {
        if (!m_entities.contains(name) || m_rebuildPending) return;
        if (componentSignature() != m_signature)
            scheduleRebuild();
        else
            refresh();
    });
    rebuild();
}

std::vector<model::ComponentInfo> Inspector::sharedComponents() const {
    if (m_entities.isEmpty()) return {};
    std::vector<model::ComponentInfo> shared = m_document.components(m_entities.front());
    for (int i = 1; i < m_entities.size(); ++i) {
        std::vector<model::ComponentInfo> other = m_document.components(m_entities[i]);
        std::erase_if(shared, [&](const model::ComponentInfo& c) {
            const model::ComponentInfo* match = m_document.findComponent(other, c.name);
            return !match || match->typeName != c.typeName;
        });
    }
    return shared;
}

QStringList Inspector::componentSignature() const {
    QStringList signature;
    for (const model::ComponentInfo& c : sharedComponents())
        signature << c.name + ':' + c.typeName + (c.fromTemplate ? "" : "+");
    return signature;
}

void Inspector::scheduleRebuild() {
    if (m_rebuildPending) return;
    m_rebuildPending = true;
    QTimer::singleShot(0, this, [this] {
        if (m_rebuildPending) rebuild();
    });
}

void Inspector::flushRebuild() const {
    if (m_rebuildPending) const_cast<Inspector*>(this)->rebuild();
}

PropertyEditor* Inspector::editor(const QString& component, const QString& property) const {
    flushRebuild();
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return row.editor;
    return nullptr;
}

QString Inspector::originText(const QString& component, const QString& property) const {
    flushRebuild();
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return row.origin->text();
    return {};
}

QPushButton* Inspector::commandButton(const QString& component, const QString& command) const {
    flushRebuild();
    for (const CommandRow& row : m_commands)
        if (row.component == component && row.command == command) return row.button;
    return nullptr;
}

QList<QLineEdit*> Inspector::commandArguments(const QString& component,
                                              const QString& command) const {
    flushRebuild();
    for (const CommandRow& row : m_commands)
        if (row.component == component && row.command == command) return row.arguments;
    return {};
}

void Inspector::runCommand(const QString& component, const QString& command,
                           const QStringList& arguments) {
    // The console's path: the same line a designer would type, on every shown entity.
    model::SceneConsole console(m_document);
    model::UndoStack& undo = m_document.undoStack();
    bool several = m_entities.size() > 1;
    if (several)
        undo.beginMacro(
            tr("Run %1.%2 on %3 entities").arg(component, command).arg(m_entities.size()));
    QStringList messages;
    bool ok = true;
    const QStringList entities = m_entities; // a command's edit may rebuild the view
    for (const QString& entity : entities) {
        QString line = QStringLiteral("%1.%2.%3").arg(entity, component, command);
        for (const QString& argument : arguments)
            line +=
                QLatin1Char(' ') + (argument.contains(QLatin1Char(' ')) && !argument.startsWith('"')
                                        ? QLatin1Char('"') + argument + QLatin1Char('"')
                                        : argument);
        model::ConsoleOutput output = console.execute(line);
        ok = ok && output.ok;
        core::log(output.ok ? core::LogLevel::Info : core::LogLevel::Warning, "console",
                  line.toStdString() +
                      (output.text.isEmpty() ? "" : ": " + output.text.toStdString()));
        messages << (output.text.isEmpty() ? line : output.text.section(QLatin1Char('\n'), 0, 0));
    }
    if (several) undo.endMacro();
    Q_EMIT statusMessage((ok ? QString() : tr("Failed: ")) + messages.join(QStringLiteral("; ")));
}

void Inspector::rebuild() {
    m_rebuildPending = false;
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
    m_entities = m_document.selection();
    m_signature = componentSignature();
    const scene::SceneEntity* entity = m_document.entity(shownEntity());
    if (!entity) {
        m_entities.clear();
        auto* hint = new QLabel(tr("Select an entity to inspect it."), m_content);
        hint->setEnabled(false);
        m_layout->addWidget(hint);
        m_layout->addStretch();
        return;
    }
    bool several = m_entities.size() > 1;
    QString header =
        several
            ? tr("<b>%1 entities</b> &nbsp; <small>%2</small><br><small>Showing the components "
                 "they share; an edit sets every one of them.</small>")
                  .arg(m_entities.size())
                  .arg(
                      QStringList(m_entities.mid(0, 6)).join(QStringLiteral(", ")).toHtmlEscaped() +
                      (m_entities.size() > 6 ? QStringLiteral(", …") : QString()))
            : QStringLiteral("<b>%1</b> &nbsp; <i>%2</i>")
                  .arg(shownEntity().toHtmlEscaped(), qs(entity->templateName).toHtmlEscaped());
    auto* headerLabel = new QLabel(header, m_content);
    headerLabel->setObjectName("inspectorHeader");
    headerLabel->setWordWrap(true);
    m_layout->addWidget(headerLabel);

    const scene::Registries& registries = m_document.registries();
    // A reference picker offers every entity's components, and this entity's as @this.
    model::Document* document = &m_document;
    QString first = shownEntity();
    ReferenceSource references = [document, first] {
        QStringList choices{QString()};
        for (const model::ComponentInfo& c : document->components(first))
            choices << QStringLiteral("@this.") + c.name;
        for (const std::string& name : document->scene().entityNames())
            for (const model::ComponentInfo& c : document->components(qs(name)))
                choices << QStringLiteral("@%1.%2").arg(qs(name), c.name);
        return choices;
    };
    for (const model::ComponentInfo& component : sharedComponents()) {
        auto* box =
            new QGroupBox(component.name == component.typeName
                              ? component.name
                              : QStringLiteral("%1 (%2)").arg(component.name, component.typeName),
                          m_content);
        box->setObjectName(QStringLiteral("component:") + component.name);
        auto* form = new QFormLayout(box);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        if (!component.type) {
            form->addRow(
                new QLabel(tr("Unknown component type `%1`.").arg(component.typeName), box));
            m_layout->addWidget(box);
            continue;
        }
        box->setToolTip(qs(component.type->doc));
        if (!component.fromTemplate && !several) {
            auto* remove = new QPushButton(tr("Remove component"), box);
            QString name = component.name;
            connect(remove, &QPushButton::clicked, this, [this, name] {
                QString error;
                if (!m_document.removeComponent(shownEntity(), name, &error))
                    Q_EMIT statusMessage(error);
            });
            form->addRow(remove);
        }
        for (const scene::PropertyDesc& desc : component.type->properties) {
            Row row{component.name, qs(desc.name)};
            row.editor = createPropertyEditor(desc, registries.propertyTypes, m_document.files(),
                                              m_document.project().packages, box, references);
            row.editor->setObjectName(
                QStringLiteral("editor:%1.%2").arg(row.component, row.property));
            row.origin = new QLabel(box);
            row.origin->setMinimumWidth(70);
            row.reset = new QToolButton(box);
            row.reset->setText(QStringLiteral("↺"));
            row.reset->setToolTip(tr("Reset to template"));
            auto* line = new QWidget(box);
            auto* h = new QHBoxLayout(line);
            h->setContentsMargins(0, 0, 0, 0);
            h->addWidget(row.editor, 1);
            h->addWidget(row.origin);
            h->addWidget(row.reset);
            auto* label = new QLabel(row.property, box);
            label->setToolTip(QStringLiteral("%1 (%2)").arg(qs(desc.doc), qs(desc.type)));
            form->addRow(label, line);
            QString componentName = row.component, property = row.property;
            connect(row.editor, &PropertyEditor::edited, this,
                    [this, componentName, property](const QString& text, bool merge) {
                        QString error;
                        if (!m_document.setPropertyOf(m_entities, componentName, property, text,
                                                      &error, merge)) {
                            Q_EMIT statusMessage(error);
                            refresh(); // show the value that is really there
                        }
                    });
            connect(row.editor, &PropertyEditor::editedEach, this,
                    [this, componentName, property](const QStringList& texts, bool merge) {
                        QString error;
                        if (texts.size() != m_entities.size() ||
                            !m_document.setPropertiesOf(m_entities, componentName, property, texts,
                                                        &error, merge)) {
                            Q_EMIT statusMessage(error);
                            refresh();
                        }
                    });
            connect(row.reset, &QToolButton::clicked, this, [this, componentName, property] {
                m_document.resetPropertyOf(m_entities, componentName, property);
            });
            m_rows.push_back(row);
        }
        // Commands: a button per command with a field per argument, run like a console line.
        for (const scene::CommandDesc& command : component.type->commands) {
            CommandRow commandRow{component.name, qs(command.name)};
            auto* line = new QWidget(box);
            auto* h = new QHBoxLayout(line);
            h->setContentsMargins(0, 0, 0, 0);
            commandRow.button = new QPushButton(qs(command.name), line);
            commandRow.button->setObjectName(
                QStringLiteral("command:%1.%2").arg(component.name, qs(command.name)));
            commandRow.button->setToolTip(
                tr("%1\nRuns as the console line %2.%3.%4%5; what it changes is an undoable edit.")
                    .arg(qs(command.doc), several ? tr("<entity>") : shownEntity(), component.name,
                         qs(command.name), command.args.empty() ? QString() : tr(" <arguments>")));
            h->addWidget(commandRow.button);
            for (const scene::CommandArg& arg : command.args) {
                auto* field = new QLineEdit(line);
                field->setPlaceholderText(
                    QStringLiteral("%1 (%2)").arg(qs(arg.name), qs(arg.type)));
                field->setObjectName(QStringLiteral("argument:%1").arg(qs(arg.name)));
                h->addWidget(field, 1);
                commandRow.arguments << field;
            }
            QString componentName = component.name, commandName = qs(command.name);
            QList<QLineEdit*> fields = commandRow.arguments;
            auto run = [this, componentName, commandName, fields] {
                QStringList arguments;
                for (QLineEdit* field : fields)
                    arguments << field->text().trimmed();
                runCommand(componentName, commandName, arguments);
            };
            connect(commandRow.button, &QPushButton::clicked, this, run);
            for (QLineEdit* field : fields)
                connect(field, &QLineEdit::returnPressed, this, run);
            form->addRow(tr("command"), line);
            m_commands.push_back(commandRow);
        }
        m_layout->addWidget(box);
    }

    if (!several) {
        // Add a component the template does not have.
        auto* add = new QGroupBox(tr("Add component"), m_content);
        auto* h = new QHBoxLayout(add);
        auto* types = new QComboBox(add);
        for (const scene::ComponentType* type : registries.componentTypes.all())
            types->addItem(qs(type->name));
        auto* name = new QLineEdit(add);
        name->setPlaceholderText(tr("name (default: the type)"));
        auto* button = new QPushButton(tr("Add"), add);
        h->addWidget(types, 1);
        h->addWidget(name, 1);
        h->addWidget(button);
        connect(button, &QPushButton::clicked, this, [this, types, name] {
            QString error;
            QString componentName =
                name->text().trimmed().isEmpty() ? types->currentText() : name->text().trimmed();
            if (!m_document.addComponent(shownEntity(), componentName, types->currentText(),
                                         &error))
                Q_EMIT statusMessage(error);
        });
        m_layout->addWidget(add);
    }
    m_layout->addStretch();
    refresh();
}

void Inspector::refresh() {
    for (Row& row : m_rows) {
        QStringList values;
        bool anyOverride = false, mixed = false;
        for (const QString& entity : m_entities) {
            QString value = m_document.valueText(entity, row.component, row.property);
            if (!values.isEmpty() && value != values.front()) mixed = true;
            values << value;
            if (m_document.origin(entity, row.component, row.property).kind ==
                scene::ValueOrigin::Kind::Override)
                anyOverride = true;
        }
        row.reset->setEnabled(anyOverride);
        if (mixed) {
            row.editor->setMixedValues(values);
            row.origin->setText(tr("<i>mixed</i>"));
            row.origin->setToolTip(tr("The selected entities have different values."));
            continue;
        }
        row.editor->setValueText(values.value(0));
        scene::ValueOrigin origin = m_document.origin(shownEntity(), row.component, row.property);
        switch (origin.kind) {
        case scene::ValueOrigin::Kind::Override:
            row.origin->setText(tr("<b>override</b>"));
            break;
        case scene::ValueOrigin::Kind::Template: {
            // The short name fits beside the editor; the tooltip has the full name and the file.
            QString name = qs(origin.templateName);
            row.origin->setText(name.section('/', -1).toHtmlEscaped());
            break;
        }
        case scene::ValueOrigin::Kind::TypeDefault:
            row.origin->setText(tr("<i>default</i>"));
            break;
        }
        row.origin->setToolTip(qs(origin.describe()));
    }
}

} // namespace kage::studio::ui
