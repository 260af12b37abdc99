#include "editor/ui/Inspector.h"

#include "editor/model/Document.h"
#include "editor/ui/PropertyEditors.h"

#include <QComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QToolButton>
#include <QVBoxLayout>

namespace kage::studio::ui {

namespace {
QString qs(const std::string& text) { return QString::fromStdString(text); }
} // namespace

Inspector::Inspector(model::Document& document, QWidget* parent) : QWidget(parent), m_document(document) {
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
        if (m_document.currentEntity() != m_entity) rebuild();
    });
    connect(&m_document, &model::Document::entityChanged, this, [this](const QString& name) {
        if (name != m_entity) return;
        if (componentSignature() != m_signature) rebuild();
        else refresh();
    });
    rebuild();
}

QStringList Inspector::componentSignature() const {
    QStringList signature;
    for (const model::ComponentInfo& c : m_document.components(m_entity))
        signature << c.name + ':' + c.typeName + (c.fromTemplate ? "" : "+");
    return signature;
}

PropertyEditor* Inspector::editor(const QString& component, const QString& property) const {
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return row.editor;
    return nullptr;
}

void Inspector::rebuild() {
    m_rows.clear();
    while (QLayoutItem* item = m_layout->takeAt(0)) {
        delete item->widget();
        delete item;
    }
    m_entity = m_document.currentEntity();
    m_signature = componentSignature();
    const scene::SceneEntity* entity = m_document.entity(m_entity);
    if (!entity) {
        auto* hint = new QLabel(tr("Select an entity to inspect it."), m_content);
        hint->setEnabled(false);
        m_layout->addWidget(hint);
        m_layout->addStretch();
        return;
    }
    QString header = QStringLiteral("<b>%1</b> &nbsp; <i>%2</i>").arg(m_entity.toHtmlEscaped(),
                                                                       qs(entity->templateName).toHtmlEscaped());
    if (m_document.selection().size() > 1)
        header += tr("<br><small>%1 entities selected; showing the first.</small>").arg(m_document.selection().size());
    m_layout->addWidget(new QLabel(header, m_content));

    const scene::Registries& registries = m_document.registries();
    for (const model::ComponentInfo& component : m_document.components(m_entity)) {
        auto* box = new QGroupBox(component.name == component.typeName
                                      ? component.name
                                      : QStringLiteral("%1 (%2)").arg(component.name, component.typeName),
                                  m_content);
        box->setObjectName(QStringLiteral("component:") + component.name);
        auto* form = new QFormLayout(box);
        form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        if (!component.type) {
            form->addRow(new QLabel(tr("Unknown component type `%1`.").arg(component.typeName), box));
            m_layout->addWidget(box);
            continue;
        }
        box->setToolTip(qs(component.type->doc));
        if (!component.fromTemplate) {
            auto* remove = new QPushButton(tr("Remove component"), box);
            QString name = component.name;
            connect(remove, &QPushButton::clicked, this, [this, name] {
                QString error;
                if (!m_document.removeComponent(m_entity, name, &error)) Q_EMIT statusMessage(error);
            });
            form->addRow(remove);
        }
        for (const scene::PropertyDesc& desc : component.type->properties) {
            Row row{component.name, qs(desc.name)};
            row.editor = createPropertyEditor(desc, registries.propertyTypes, m_document.files(),
                                              m_document.project().packages, box);
            row.editor->setObjectName(QStringLiteral("editor:%1.%2").arg(row.component, row.property));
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
                        if (!m_document.setProperty(m_entity, componentName, property, text, &error, merge)) {
                            Q_EMIT statusMessage(error);
                            refresh(); // show the value that is really there
                        }
                    });
            connect(row.reset, &QToolButton::clicked, this, [this, componentName, property] {
                m_document.resetProperty(m_entity, componentName, property);
            });
            m_rows.push_back(row);
        }
        // Commands run on live entities; the editor holds only the document until play in editor.
        for (const scene::CommandDesc& command : component.type->commands) {
            auto* line = new QWidget(box);
            auto* h = new QHBoxLayout(line);
            h->setContentsMargins(0, 0, 0, 0);
            for (const scene::CommandArg& arg : command.args) {
                auto* field = new QLineEdit(line);
                field->setPlaceholderText(QStringLiteral("%1 (%2)").arg(qs(arg.name), qs(arg.type)));
                field->setEnabled(false);
                h->addWidget(field);
            }
            auto* run = new QPushButton(qs(command.name), line);
            run->setEnabled(false);
            run->setToolTip(tr("%1\nCommands run on live entities: available with play in editor.").arg(qs(command.doc)));
            line->setToolTip(run->toolTip());
            h->insertWidget(0, run);
            form->addRow(tr("command"), line);
        }
        m_layout->addWidget(box);
    }

    // Add a component the template does not have.
    auto* add = new QGroupBox(tr("Add component"), m_content);
    auto* h = new QHBoxLayout(add);
    auto* types = new QComboBox(add);
    for (const scene::ComponentType* type : registries.componentTypes.all()) types->addItem(qs(type->name));
    auto* name = new QLineEdit(add);
    name->setPlaceholderText(tr("name (default: the type)"));
    auto* button = new QPushButton(tr("Add"), add);
    h->addWidget(types, 1);
    h->addWidget(name, 1);
    h->addWidget(button);
    connect(button, &QPushButton::clicked, this, [this, types, name] {
        QString error;
        QString componentName = name->text().trimmed().isEmpty() ? types->currentText() : name->text().trimmed();
        if (!m_document.addComponent(m_entity, componentName, types->currentText(), &error))
            Q_EMIT statusMessage(error);
    });
    m_layout->addWidget(add);
    m_layout->addStretch();
    refresh();
}

void Inspector::refresh() {
    for (Row& row : m_rows) {
        row.editor->setValueText(m_document.valueText(m_entity, row.component, row.property));
        scene::ValueOrigin origin = m_document.origin(m_entity, row.component, row.property);
        bool overridden = origin.kind == scene::ValueOrigin::Kind::Override;
        switch (origin.kind) {
        case scene::ValueOrigin::Kind::Override: row.origin->setText(tr("<b>override</b>")); break;
        case scene::ValueOrigin::Kind::Template: {
            // The short name fits beside the editor; the tooltip has the full name and the file.
            QString name = qs(origin.templateName);
            row.origin->setText(name.section('/', -1).toHtmlEscaped());
            break;
        }
        case scene::ValueOrigin::Kind::TypeDefault: row.origin->setText(tr("<i>default</i>")); break;
        }
        row.origin->setToolTip(qs(origin.describe()));
        row.reset->setEnabled(overridden);
    }
}

} // namespace kage::studio::ui
