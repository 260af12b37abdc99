#include "editor/ui/TemplateEditor.h"

#include "editor/model/Document.h"
#include "editor/ui/PropertyEditors.h"

#include <QCheckBox>
#include <QComboBox>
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
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <functional>

namespace kage::studio::ui {

namespace {
QString qs(const std::string& text) {
    return QString::fromStdString(text);
}
std::string ss(const QString& text) {
    return text.toStdString();
}
} // namespace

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
    m_content = new QWidget(scroll);
    m_layout = new QVBoxLayout(m_content);
    scroll->setWidget(m_content);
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
        if (!m_document.templates().find(ss(m_template))) m_template.clear();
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
                auto* item = new QTreeWidgetItem(parentItem, {qs(t->shortName())});
                item->setData(0, Qt::UserRole, qs(child));
                QStringList parents;
                for (const std::string& p : t->parents)
                    parents << qs(p);
                item->setText(1, parents.join(QStringLiteral(", ")));
                item->setToolTip(0, qs(child));
                if (!t->complete)
                    item->setForeground(
                        0, m_tree->palette().brush(QPalette::Disabled, QPalette::Text));
                addChildren(item, child, depth + 1);
            }
        };
    for (const std::string& name : library.names()) {
        const scene::EntityTemplate* t = library.find(name);
        if (!t || !t->parents.empty()) continue;
        auto* item = new QTreeWidgetItem(m_tree, {qs(name)});
        item->setData(0, Qt::UserRole, qs(name));
        item->setToolTip(0, qs(t->description));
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
    if (!m_document.templates().find(ss(templateName))) return;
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
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return row.editor;
    return nullptr;
}

QString TemplateEditor::originText(const QString& component, const QString& property) const {
    flushRebuild();
    for (const Row& row : m_rows)
        if (row.component == component && row.property == property) return row.origin->text();
    return {};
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
        packages << qs(p);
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
    m_rows.clear();
    m_title = nullptr;
    m_parents = nullptr;
    m_description = nullptr;
    m_complete = nullptr;
    m_instances = nullptr;
    while (QLayoutItem* item = m_layout->takeAt(0)) {
        if (QWidget* widget = item->widget()) {
            // Later: this may run inside one of its children's signals.
            widget->hide();
            widget->deleteLater();
        }
        delete item;
    }
    m_signature.clear();
    const scene::EntityTemplate* t = m_document.templates().find(ss(m_template));
    if (!t) {
        auto* hint = new QLabel(
            tr("Choose a template in the tree (or double-click one in the project browser)."),
            m_content);
        hint->setWordWrap(true);
        hint->setEnabled(false);
        m_layout->addWidget(hint);
        m_layout->addStretch();
        return;
    }
    m_title = new QLabel(QStringLiteral("<b>%1</b><br><small>%2</small>")
                             .arg(m_template.toHtmlEscaped(), qs(t->file).toHtmlEscaped()),
                         m_content);
    m_title->setWordWrap(true);
    m_layout->addWidget(m_title);

    auto* general = new QGroupBox(tr("Template"), m_content);
    auto* form = new QFormLayout(general);
    QStringList parents;
    for (const std::string& p : t->parents)
        parents << qs(p);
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
            if (const scene::EntityTemplate* now = m_document.templates().find(ss(m_template)))
                for (const std::string& p : now->parents)
                    current << qs(p);
            m_parents->setText(current.join(QStringLiteral(", ")));
        }
    });
    form->addRow(tr("Parents"), m_parents);
    m_description = new QLineEdit(qs(t->description), general);
    connect(m_description, &QLineEdit::editingFinished, this, [this] {
        QString error;
        if (!m_document.setTemplateDescription(m_template, m_description->text(), &error))
            Q_EMIT statusMessage(error);
    });
    form->addRow(tr("Description"), m_description);
    m_complete = new QCheckBox(tr("placeable (complete)"), general);
    m_complete->setChecked(t->complete);
    connect(m_complete, &QCheckBox::toggled, this, [this](bool on) {
        QString error;
        if (!m_document.setTemplateComplete(m_template, on, &error)) Q_EMIT statusMessage(error);
    });
    form->addRow(QString(), m_complete);
    m_instances = new QLabel(general);
    m_instances->setObjectName("templateInstances");
    form->addRow(tr("Instances"), m_instances);
    m_layout->addWidget(general);

    const scene::Registries& registries = m_document.registries();
    // A template's reference names the instance's own components (@this) or a scene entity's.
    model::Document* document = &m_document;
    QString shown = m_template;
    ReferenceSource references = [document, shown] {
        QStringList choices{QString()};
        for (const model::ComponentInfo& c : document->templateComponents(shown))
            choices << QStringLiteral("@this.") + c.name;
        for (const std::string& name : document->scene().entityNames())
            for (const model::ComponentInfo& c : document->components(qs(name)))
                choices << QStringLiteral("@%1.%2").arg(qs(name), c.name);
        return choices;
    };
    for (const model::ComponentInfo& component : m_document.templateComponents(m_template)) {
        m_signature << component.name + component.typeName;
        auto* box = new QGroupBox(QStringLiteral("%1 (%2)%3")
                                      .arg(component.name, component.typeName,
                                           component.fromTemplate ? tr(" — inherited") : QString()),
                                  m_content);
        auto* rows = new QFormLayout(box);
        rows->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
        if (!component.type) {
            rows->addRow(
                new QLabel(tr("Unknown component type `%1`.").arg(component.typeName), box));
            m_layout->addWidget(box);
            continue;
        }
        box->setToolTip(qs(component.type->doc));
        for (const scene::PropertyDesc& desc : component.type->properties) {
            Row row{component.name, qs(desc.name)};
            row.editor = createPropertyEditor(desc, registries.propertyTypes, m_document.files(),
                                              m_document.project().packages, box, references);
            row.editor->setObjectName(
                QStringLiteral("templateEditor:%1.%2").arg(row.component, row.property));
            row.origin = new QLabel(box);
            row.origin->setMinimumWidth(70);
            row.reset = new QToolButton(box);
            row.reset->setText(QStringLiteral("↺"));
            row.reset->setToolTip(tr("Inherit the value again"));
            auto* line = new QWidget(box);
            auto* h = new QHBoxLayout(line);
            h->setContentsMargins(0, 0, 0, 0);
            h->addWidget(row.editor, 1);
            h->addWidget(row.origin);
            h->addWidget(row.reset);
            auto* label = new QLabel(row.property, box);
            label->setToolTip(QStringLiteral("%1 (%2)").arg(qs(desc.doc), qs(desc.type)));
            rows->addRow(label, line);
            QString componentName = row.component, property = row.property;
            connect(row.editor, &PropertyEditor::edited, this,
                    [this, componentName, property](const QString& text, bool merge) {
                        QString error;
                        if (!m_document.setTemplateValue(m_template, componentName, property, text,
                                                         &error, merge)) {
                            Q_EMIT statusMessage(error);
                            refresh();
                        }
                    });
            connect(row.reset, &QToolButton::clicked, this, [this, componentName, property] {
                m_document.resetTemplateValue(m_template, componentName, property);
            });
            m_rows.push_back(row);
        }
        m_layout->addWidget(box);
    }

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
        if (!m_document.addTemplateComponent(m_template, componentName, types->currentText(),
                                             &error))
            Q_EMIT statusMessage(error);
    });
    m_layout->addWidget(add);
    m_layout->addStretch();
    refresh();
}

void TemplateEditor::refresh() {
    const scene::EntityTemplate* t = m_document.templates().find(ss(m_template));
    if (t && m_parents && !m_parents->hasFocus()) {
        QStringList parents;
        for (const std::string& p : t->parents)
            parents << qs(p);
        QSignalBlocker block(m_parents);
        m_parents->setText(parents.join(QStringLiteral(", ")));
    }
    if (t && m_description && !m_description->hasFocus()) {
        QSignalBlocker block(m_description);
        m_description->setText(qs(t->description));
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
    for (Row& row : m_rows) {
        row.editor->setValueText(
            m_document.templateValueText(m_template, row.component, row.property));
        scene::ValueOrigin origin =
            m_document.templateValueOrigin(m_template, row.component, row.property);
        bool own = origin.kind == scene::ValueOrigin::Kind::Template &&
                   qs(origin.templateName) == m_template;
        if (own)
            row.origin->setText(tr("<b>set here</b>"));
        else if (origin.kind == scene::ValueOrigin::Kind::Template)
            row.origin->setText(qs(origin.templateName).section('/', -1).toHtmlEscaped());
        else
            row.origin->setText(tr("<i>default</i>"));
        row.origin->setToolTip(qs(origin.describe()));
        row.reset->setEnabled(own);
    }
}

} // namespace kage::studio::ui
