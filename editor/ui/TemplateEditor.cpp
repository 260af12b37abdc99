#include "editor/ui/TemplateEditor.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"
#include "editor/ui/PropertyEditors.h"

#include <QCheckBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QSplitter>
#include <QTimer>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <functional>

namespace kage::studio::ui {

TemplateEditor::TemplateEditor(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(2, 2, 2, 2);
    auto* buttons = new QHBoxLayout;
    auto* create = new QPushButton(tr("New…"), this);
    create->setToolTip(tr("A new template without parents"));
    auto* derive = new QPushButton(tr("Derive…"), this);
    derive->setToolTip(tr("A new template inheriting from the chosen one"));
    derive->setObjectName("deriveTemplate");
    buttons->addWidget(create);
    buttons->addWidget(derive);
    buttons->addStretch();
    outer->addLayout(buttons);
    connect(create, &QPushButton::clicked, this, [this] { askNew(false); });
    connect(derive, &QPushButton::clicked, this, [this] { askNew(true); });

    auto* splitter = new QSplitter(Qt::Vertical, this);
    outer->addWidget(splitter, 1);
    m_tree = new QTreeWidget(splitter);
    m_tree->setObjectName("templateTree");
    m_tree->setHeaderLabels({tr("Template"), tr("Parents")});
    m_tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    splitter->addWidget(m_tree);
    auto* scroll = new QScrollArea(splitter);
    scroll->setWidgetResizable(true);
    m_form = new ComponentForm(m_document, scroll);
    scroll->setWidget(m_form);
    connect(m_form, &ComponentForm::statusMessage, this, &TemplateEditor::statusMessage);
    connect(m_form, &ComponentForm::valueRefused, this, [this](const QString& error) {
        Q_EMIT statusMessage(error);
        refresh();
    });
    splitter->addWidget(scroll);
    splitter->setStretchFactor(1, 2);

    connect(m_tree, &QTreeWidget::currentItemChanged, this, [this](QTreeWidgetItem* item) {
        if (item) showTemplate(item->data(0, Qt::UserRole).toString());
    });
    connect(&m_document, &model::Document::opened, this, [this] {
        m_template.clear();
        reloadTree();
        scheduleRebuild();
    });
    connect(&m_document, &model::Document::templatesChanged, this, [this] {
        reloadTree();
        if (!m_document.templates().find(toStd(m_template))) m_template.clear();
        scheduleRebuild();
    });
    connect(&m_document, &model::Document::templateChanged, this, [this](const QString& name) {
        // An edit of a parent changes what the shown template inherits.
        if (m_template.isEmpty()) return;
        QStringList signature;
        for (const model::ComponentInfo& c : m_document.templateComponents(m_template))
            signature << c.name + c.typeName;
        // Same components: the values change in place, so the widget being typed in (whose
        // signal made this edit) stays; new or removed components rebuild later.
        Q_UNUSED(name);
        if (signature != m_signature)
            scheduleRebuild();
        else if (!m_rebuildPending)
            refresh();
    });
    reloadTree();
    rebuild();
}

void TemplateEditor::reloadTree() {
    QSignalBlocker block(m_tree);
    m_tree->clear();
    if (!m_document.isOpen()) return;
    const scene::TemplateLibrary& library = m_document.templates();
    std::function<void(QTreeWidgetItem*, const std::string&, int)> addChildren =
        [&](QTreeWidgetItem* parentItem, const std::string& name, int depth) {
            if (depth > 32) return; // a cycle the library reports elsewhere
            for (const std::string& child : library.children(name)) {
                const scene::EntityTemplate* t = library.find(child);
                auto* item = new QTreeWidgetItem(parentItem, {toQt(t->shortName())});
                item->setData(0, Qt::UserRole, toQt(child));
                QStringList parents;
                for (const std::string& p : t->parents)
                    parents << toQt(p);
                item->setText(1, parents.join(QStringLiteral(", ")));
                item->setToolTip(0, toQt(child));
                if (!t->complete)
                    item->setForeground(
                        0, m_tree->palette().brush(QPalette::Disabled, QPalette::Text));
                addChildren(item, child, depth + 1);
            }
        };
    for (const std::string& name : library.names()) {
        const scene::EntityTemplate* t = library.find(name);
        if (!t || !t->parents.empty()) continue;
        auto* item = new QTreeWidgetItem(m_tree, {toQt(name)});
        item->setData(0, Qt::UserRole, toQt(name));
        item->setToolTip(0, toQt(t->description));
        if (!t->complete)
            item->setForeground(0, m_tree->palette().brush(QPalette::Disabled, QPalette::Text));
        addChildren(item, name, 0);
    }
    m_tree->expandToDepth(0);
    if (!m_template.isEmpty())
        for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
            if ((*it)->data(0, Qt::UserRole).toString() == m_template) {
                m_tree->setCurrentItem(*it);
                break;
            }
}

void TemplateEditor::showTemplate(const QString& templateName) {
    if (!m_document.templates().find(toStd(templateName))) return;
    m_template = templateName;
    {
        QSignalBlocker block(m_tree);
        QTreeWidgetItem* current = m_tree->currentItem();
        if (!current || current->data(0, Qt::UserRole).toString() != templateName)
            for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
                if ((*it)->data(0, Qt::UserRole).toString() == templateName) {
                    m_tree->setCurrentItem(*it);
                    break;
                }
    }
    rebuild();
}

void TemplateEditor::scheduleRebuild() {
    if (m_rebuildPending) return;
    m_rebuildPending = true;
    QTimer::singleShot(0, this, [this] {
        if (m_rebuildPending) rebuild();
    });
}

void TemplateEditor::flushRebuild() const {
    if (m_rebuildPending) const_cast<TemplateEditor*>(this)->rebuild();
}

PropertyEditor* TemplateEditor::editor(const QString& component, const QString& property) const {
    flushRebuild();
    return m_form->editor(component, property);
}

QString TemplateEditor::originText(const QString& component, const QString& property) const {
    flushRebuild();
    return m_form->originText(component, property);
}

QString TemplateEditor::createTemplate(const QString& package, const QString& name,
                                       const QStringList& parents, bool complete) {
    QString error;
    QString created = m_document.createTemplate(package, name, parents, complete, &error);
    if (created.isEmpty())
        Q_EMIT statusMessage(error);
    else
        showTemplate(created);
    return created;
}

void TemplateEditor::askNew(bool derive) {
    if (!m_document.isOpen() || (derive && m_template.isEmpty())) return;
    QStringList packages;
    for (const std::string& p : m_document.project().packages)
        packages << toQt(p);
    // The project's own package (the last) is where new work usually goes.
    QString defaultPackage =
        derive ? m_template.section('/', 0, 0) : packages.value(packages.size() - 1);
    bool ok = false;
    QString package =
        QInputDialog::getItem(this, tr("New template"), tr("Package:"), packages,
                              std::max<int>(0, int(packages.indexOf(defaultPackage))), false, &ok);
    if (!ok) return;
    QString suggestion = derive ? m_template.section('/', 1) + QStringLiteral("Variant")
                                : QStringLiteral("NewTemplate");
    QString name = QInputDialog::getText(this, tr("New template"), tr("Name:"), QLineEdit::Normal,
                                         suggestion, &ok);
    if (!ok || name.trimmed().isEmpty()) return;
    createTemplate(package, name.trimmed(), derive ? QStringList{m_template} : QStringList{});
}

void TemplateEditor::rebuild() {
    m_rebuildPending = false;
    m_title = nullptr;
    m_parents = nullptr;
    m_description = nullptr;
    m_complete = nullptr;
    m_instances = nullptr;
    m_form->clear();
    m_signature.clear();
    const scene::EntityTemplate* t = m_document.templates().find(toStd(m_template));
    if (!t) {
        m_form
            ->showHint(
                tr("Choose a template in the tree (or double-click one in the project browser)."))
            ->setWordWrap(true);
        return;
    }
    m_title = new QLabel(QStringLiteral("<b>%1</b><br><small>%2</small>")
                             .arg(m_template.toHtmlEscaped(), toQt(t->file).toHtmlEscaped()),
                         m_form);
    m_title->setWordWrap(true);
    m_form->addWidget(m_title);
    addGeneral(*t);
    std::vector<model::ComponentInfo> components = m_document.templateComponents(m_template);
    for (const model::ComponentInfo& component : components)
        m_signature << component.name + component.typeName;
    m_form->addComponents(components, formHost());
    refresh();
}

void TemplateEditor::addGeneral(const scene::EntityTemplate& shown) {
    auto* general = new QGroupBox(tr("Template"), m_form);
    auto* form = new QFormLayout(general);
    QStringList parents;
    for (const std::string& p : shown.parents)
        parents << toQt(p);
    m_parents = new QLineEdit(parents.join(QStringLiteral(", ")), general);
    m_parents->setObjectName("templateParents");
    m_parents->setToolTip(
        tr("Parents in order, separated by commas; later parents override earlier ones."));
    connect(m_parents, &QLineEdit::editingFinished, this, [this] {
        QStringList list;
        for (const QString& p : m_parents->text().split(QLatin1Char(','), Qt::SkipEmptyParts))
            if (!p.trimmed().isEmpty()) list << p.trimmed();
        QString error;
        if (!m_document.setTemplateParents(m_template, list, &error)) {
            Q_EMIT statusMessage(error);
            QStringList current;
            if (const scene::EntityTemplate* now = m_document.templates().find(toStd(m_template)))
                for (const std::string& p : now->parents)
                    current << toQt(p);
            m_parents->setText(current.join(QStringLiteral(", ")));
        }
    });
    form->addRow(tr("Parents"), m_parents);
    m_description = new QLineEdit(toQt(shown.description), general);
    connect(m_description, &QLineEdit::editingFinished, this, [this] {
        QString error;
        if (!m_document.setTemplateDescription(m_template, m_description->text(), &error))
            Q_EMIT statusMessage(error);
    });
    form->addRow(tr("Description"), m_description);
    m_complete = new QCheckBox(tr("placeable (complete)"), general);
    m_complete->setChecked(shown.complete);
    connect(m_complete, &QCheckBox::toggled, this, [this](bool on) {
        QString error;
        if (!m_document.setTemplateComplete(m_template, on, &error)) Q_EMIT statusMessage(error);
    });
    form->addRow(QString(), m_complete);
    m_instances = new QLabel(general);
    m_instances->setObjectName("templateInstances");
    form->addRow(tr("Instances"), m_instances);
    m_form->addWidget(general);
}

ComponentForm::Host TemplateEditor::formHost() {
    ComponentForm::Host host;
    host.editorName = QStringLiteral("templateEditor");
    host.resetToolTip = tr("Inherit the value again");
    host.title = [](const model::ComponentInfo& component) {
        return QStringLiteral("%1 (%2)%3")
            .arg(component.name, component.typeName,
                 component.fromTemplate ? tr(" — inherited") : QString());
    };
    // A template's reference names the instance's own components (@this) or a scene entity's.
    model::Document* document = &m_document;
    QString shown = m_template;
    host.references = [document, shown] {
        QStringList choices{QString()};
        for (const model::ComponentInfo& c : document->templateComponents(shown))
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
        return m_document.setTemplateValue(m_template, component, property, text, error, merge);
    };
    host.reset = [this](const QString& component, const QString& property) {
        m_document.resetTemplateValue(m_template, component, property);
    };
    host.addComponent = [this](const QString& name, const QString& type, QString* error) {
        return m_document.addTemplateComponent(m_template, name, type, error);
    };
    return host;
}

ComponentForm::PropertyState TemplateEditor::propertyState(const QString& component,
                                                           const QString& property) const {
    ComponentForm::PropertyState state;
    state.values << m_document.templateValueText(m_template, component, property);
    scene::ValueOrigin origin = m_document.templateValueOrigin(m_template, component, property);
    bool own = origin.kind == scene::ValueOrigin::Kind::Template &&
               toQt(origin.templateName) == m_template;
    if (own)
        state.origin = tr("<b>set here</b>");
    else if (origin.kind == scene::ValueOrigin::Kind::Template)
        state.origin = toQt(origin.templateName).section('/', -1).toHtmlEscaped();
    else
        state.origin = tr("<i>default</i>");
    state.originToolTip = toQt(origin.describe());
    state.resettable = own;
    return state;
}

void TemplateEditor::refresh() {
    const scene::EntityTemplate* t = m_document.templates().find(toStd(m_template));
    if (t && m_parents && !m_parents->hasFocus()) {
        QStringList parents;
        for (const std::string& p : t->parents)
            parents << toQt(p);
        QSignalBlocker block(m_parents);
        m_parents->setText(parents.join(QStringLiteral(", ")));
    }
    if (t && m_description && !m_description->hasFocus()) {
        QSignalBlocker block(m_description);
        m_description->setText(toQt(t->description));
    }
    if (t && m_complete) {
        QSignalBlocker block(m_complete);
        m_complete->setChecked(t->complete);
    }
    if (m_instances) {
        QStringList instances = m_document.templateInstances(m_template);
        m_instances->setText(instances.isEmpty() ? tr("none in this scene")
                                                 : tr("%1 in this scene").arg(instances.size()));
        m_instances->setToolTip(instances.mid(0, 40).join(QLatin1Char('\n')));
    }
    m_form->refresh();
}

} // namespace kage::studio::ui
