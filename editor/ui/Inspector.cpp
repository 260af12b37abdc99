#include "editor/ui/Inspector.h"

#include "editor/model/Document.h"
#include "editor/model/SceneConsole.h"
#include "editor/model/Text.h"
#include "editor/ui/PropertyEditors.h"

#include "runtime/core/Log.h"

#include <QLabel>
#include <QScrollArea>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace kage::studio::ui {

Inspector::Inspector(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(0, 0, 0, 0);
    auto* scroll = new QScrollArea(this);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    outer->addWidget(scroll);
    m_form = new ComponentForm(m_document, scroll);
    scroll->setWidget(m_form);
    connect(m_form, &ComponentForm::statusMessage, this, &Inspector::statusMessage);
    connect(m_form, &ComponentForm::valueRefused, this, [this](const QString& error) {
        Q_EMIT statusMessage(error);
        refresh(); // show the value that is really there
    });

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
    return m_form->editor(component, property);
}

QString Inspector::originText(const QString& component, const QString& property) const {
    flushRebuild();
    return m_form->originText(component, property);
}

QPushButton* Inspector::commandButton(const QString& component, const QString& command) const {
    flushRebuild();
    return m_form->commandButton(component, command);
}

QList<QLineEdit*> Inspector::commandArguments(const QString& component,
                                              const QString& command) const {
    flushRebuild();
    return m_form->commandArguments(component, command);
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
                  toStd(line) + (output.text.isEmpty() ? "" : ": " + toStd(output.text)));
        messages << (output.text.isEmpty() ? line : output.text.section(QLatin1Char('\n'), 0, 0));
    }
    if (several) undo.endMacro();
    Q_EMIT statusMessage((ok ? QString() : tr("Failed: ")) + messages.join(QStringLiteral("; ")));
}

void Inspector::rebuild() {
    m_rebuildPending = false;
    m_form->clear();
    m_entities = m_document.selection();
    m_signature = componentSignature();
    if (!m_document.entity(shownEntity())) {
        m_entities.clear();
        m_form->showHint(tr("Select an entity to inspect it."));
        return;
    }
    addHeader();
    m_form->addComponents(sharedComponents(), formHost());
    refresh();
}

void Inspector::addHeader() {
    const scene::SceneEntity* entity = m_document.entity(shownEntity());
    QString header =
        m_entities.size() > 1
            ? tr("<b>%1 entities</b> &nbsp; <small>%2</small><br><small>Showing the components "
                 "they share; an edit sets every one of them.</small>")
                  .arg(m_entities.size())
                  .arg(
                      QStringList(m_entities.mid(0, 6)).join(QStringLiteral(", ")).toHtmlEscaped() +
                      (m_entities.size() > 6 ? QStringLiteral(", …") : QString()))
            : QStringLiteral("<b>%1</b> &nbsp; <i>%2</i>")
                  .arg(shownEntity().toHtmlEscaped(), toQt(entity->templateName).toHtmlEscaped());
    auto* headerLabel = new QLabel(header, m_form);
    headerLabel->setObjectName("inspectorHeader");
    headerLabel->setWordWrap(true);
    m_form->addWidget(headerLabel);
}

ComponentForm::Host Inspector::formHost() {
    bool several = m_entities.size() > 1;
    ComponentForm::Host host;
    host.editorName = QStringLiteral("editor");
    host.groupName = QStringLiteral("component:");
    host.resetToolTip = tr("Reset to template");
    host.title = [](const model::ComponentInfo& component) {
        return component.name == component.typeName
                   ? component.name
                   : QStringLiteral("%1 (%2)").arg(component.name, component.typeName);
    };
    // A reference picker offers every entity's components, and this entity's as @this.
    model::Document* document = &m_document;
    QString first = shownEntity();
    host.references = [document, first] {
        QStringList choices{QString()};
        for (const model::ComponentInfo& c : document->components(first))
            choices << QStringLiteral("@this.") + c.name;
        for (const std::string& name : document->scene().entityNames())
            for (const model::ComponentInfo& c : document->components(toQt(name)))
                choices << QStringLiteral("@%1.%2").arg(toQt(name), c.name);
        return choices;
    };
    host.state = [this](const QString& component, const QString& property) {
        return propertyState(component, property);
    };
    host.setValue = [this](const QString& component, const QString& property, const QString& text,
                           bool merge, QString* error) {
        return m_document.setPropertyOf(m_entities, component, property, text, error, merge);
    };
    host.setValues = [this](const QString& component, const QString& property,
                            const QStringList& texts, bool merge, QString* error) {
        return texts.size() == m_entities.size() &&
               m_document.setPropertiesOf(m_entities, component, property, texts, error, merge);
    };
    host.reset = [this](const QString& component, const QString& property) {
        m_document.resetPropertyOf(m_entities, component, property);
    };
    host.runCommand = [this](const QString& component, const QString& command,
                             const QStringList& arguments) {
        runCommand(component, command, arguments);
    };
    host.commandTarget = several ? tr("<entity>") : shownEntity();
    if (several) return host;
    // One entity: components it has beyond its template can go, others can come.
    host.removeComponent = [this](const QString& component, QString* error) {
        return m_document.removeComponent(shownEntity(), component, error);
    };
    host.addComponent = [this](const QString& name, const QString& type, QString* error) {
        return m_document.addComponent(shownEntity(), name, type, error);
    };
    return host;
}

void Inspector::refresh() {
    m_form->refresh();
}

ComponentForm::PropertyState Inspector::propertyState(const QString& component,
                                                      const QString& property) const {
    ComponentForm::PropertyState state;
    for (const QString& entity : m_entities) {
        state.values << m_document.valueText(entity, component, property);
        if (m_document.origin(entity, component, property).kind ==
            scene::ValueOrigin::Kind::Override)
            state.resettable = true;
    }
    scene::ValueOrigin origin = m_document.origin(shownEntity(), component, property);
    switch (origin.kind) {
    case scene::ValueOrigin::Kind::Override:
        state.origin = tr("<b>override</b>");
        break;
    case scene::ValueOrigin::Kind::Template:
        // The short name fits beside the editor; the tooltip has the full name and the file.
        state.origin = toQt(origin.templateName).section('/', -1).toHtmlEscaped();
        break;
    case scene::ValueOrigin::Kind::TypeDefault:
        state.origin = tr("<i>default</i>");
        break;
    }
    state.originToolTip = toQt(origin.describe());
    return state;
}

} // namespace kage::studio::ui
