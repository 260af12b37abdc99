#include "editor/ui/Outliner.h"

#include "editor/model/Document.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLineEdit>
#include <QSortFilterProxyModel>
#include <QStandardItemModel>
#include <QTimer>
#include <QTreeView>
#include <QVBoxLayout>

namespace kage::studio::ui {

namespace {
constexpr int kNameRole = Qt::UserRole + 1; // the entity's name before an in-place edit
}

Outliner::Outliner(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document), m_filter(new QLineEdit(this)),
      m_view(new QTreeView(this)), m_model(new QStandardItemModel(this)),
      m_proxy(new QSortFilterProxyModel(this)) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_filter->setPlaceholderText(tr("Search entities"));
    m_filter->setClearButtonEnabled(true);
    m_filter->setObjectName("outlinerFilter");
    layout->addWidget(m_filter);
    layout->addWidget(m_view);

    m_proxy->setSourceModel(m_model);
    m_proxy->setRecursiveFilteringEnabled(true); // a match keeps its heading visible
    m_proxy->setFilterCaseSensitivity(Qt::CaseInsensitive);
    m_proxy->setFilterKeyColumn(-1); // name or template
    m_view->setModel(m_proxy);
    m_view->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_view->setUniformRowHeights(true);
    m_view->setObjectName("outlinerTree");

    connect(m_filter, &QLineEdit::textChanged, this, [this](const QString& text) {
        m_proxy->setFilterFixedString(text);
        m_view->expandAll();
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &Outliner::selectionFromView);
    connect(m_model, &QStandardItemModel::itemChanged, this, &Outliner::itemEdited);
    connect(&m_document, &model::Document::entitiesChanged, this, &Outliner::rebuild);
    connect(&m_document, &model::Document::selectionChanged, this, &Outliner::selectFromDocument);
    rebuild();
}

void Outliner::rebuild() {
    m_syncing = true;
    m_model->clear();
    m_model->setHorizontalHeaderLabels({tr("Entity"), tr("Template")});
    const scene::SceneDescription& scene = m_document.scene();
    auto addList = [&](const QString& heading, const std::vector<scene::SceneEntity>& entities) {
        auto* group = new QStandardItem(heading);
        group->setFlags(Qt::ItemIsEnabled);
        QFont bold = group->font();
        bold.setBold(true);
        group->setFont(bold);
        auto* groupTemplate = new QStandardItem();
        groupTemplate->setFlags(Qt::ItemIsEnabled);
        for (const scene::SceneEntity& e : entities) {
            QString name = QString::fromStdString(e.name);
            auto* item = new QStandardItem(name);
            item->setData(name, kNameRole);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsEditable);
            auto* templateItem = new QStandardItem(QString::fromStdString(e.templateName));
            templateItem->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
            templateItem->setForeground(palette().color(QPalette::Disabled, QPalette::Text));
            group->appendRow({item, templateItem});
        }
        m_model->appendRow({group, groupTemplate});
    };
    if (m_document.isOpen()) {
        addList(tr("Primary"), scene.primary);
        addList(tr("Entities"), scene.entities);
    }
    m_view->expandAll();
    m_view->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_syncing = false;
    selectFromDocument();
}

QStringList Outliner::visibleEntities() const {
    QStringList names;
    for (int g = 0; g < m_proxy->rowCount(); ++g) {
        QModelIndex group = m_proxy->index(g, 0);
        for (int r = 0; r < m_proxy->rowCount(group); ++r)
            names << m_proxy->index(r, 0, group).data().toString();
    }
    return names;
}

void Outliner::selectFromDocument() {
    if (m_syncing) return;
    m_syncing = true;
    QItemSelection selection;
    QModelIndex current;
    for (int g = 0; g < m_model->rowCount(); ++g) {
        QStandardItem* group = m_model->item(g);
        for (int r = 0; r < group->rowCount(); ++r) {
            if (!m_document.selection().contains(group->child(r)->data(kNameRole).toString()))
                continue;
            QModelIndex index = m_proxy->mapFromSource(group->child(r)->index());
            if (!index.isValid()) continue; // filtered out
            selection.select(index, index.siblingAtColumn(1));
            if (!current.isValid()) current = index;
        }
    }
    m_view->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect);
    if (current.isValid()) {
        m_view->selectionModel()->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
        m_view->scrollTo(current);
    }
    m_syncing = false;
}

void Outliner::selectionFromView() {
    if (m_syncing) return;
    QStringList names;
    for (const QModelIndex& index : m_view->selectionModel()->selectedRows(0)) {
        QString name = m_proxy->mapToSource(index).data(kNameRole).toString();
        if (!name.isEmpty()) names << name;
    }
    m_syncing = true;
    m_document.setSelection(names);
    m_syncing = false;
}

void Outliner::itemEdited(QStandardItem* item) {
    if (m_syncing) return;
    QString oldName = item->data(kNameRole).toString();
    QString newName = item->text().trimmed();
    if (oldName.isEmpty() || oldName == newName) return;
    // Renaming rebuilds the tree, which must not happen inside the model's own setData.
    QTimer::singleShot(0, this, [this, oldName, newName] {
        QString error;
        if (!m_document.renameEntity(oldName, newName, &error)) {
            Q_EMIT statusMessage(error);
            rebuild(); // puts the old name back
        }
    });
}

void Outliner::renameCurrent() {
    QModelIndex current = m_view->currentIndex();
    if (current.isValid() && current.parent().isValid()) m_view->edit(current.siblingAtColumn(0));
}

} // namespace kage::studio::ui
