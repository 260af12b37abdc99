#pragma once

#include <QWidget>

class QLineEdit;
class QSortFilterProxyModel;
class QStandardItem;
class QStandardItemModel;
class QTreeView;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

/**
 * The scene's entities in a tree: primary entities (the scaffolding) and standard entities
 * under their own headings. A search filter keeps the headings of matches; several entities can
 * be selected (synced both ways with the document's selection); double-click or F2 renames in
 * place, with unique names enforced by the document.
 */
class Outliner : public QWidget {
    Q_OBJECT
public:
    explicit Outliner(model::Document& document, QWidget* parent = nullptr);

    QTreeView* view() const { return m_view; }
    QLineEdit* filter() const { return m_filter; }
    /** The names the filter lets through, in display order (tests). */
    QStringList visibleEntities() const;
    /** Starts renaming the current entity in place. */
    void renameCurrent();

Q_SIGNALS:
    void statusMessage(const QString& message);

private:
    void rebuild();
    void selectFromDocument();
    void selectionFromView();
    void itemEdited(QStandardItem* item);

    model::Document& m_document;
    QLineEdit* m_filter;
    QTreeView* m_view;
    QStandardItemModel* m_model;
    QSortFilterProxyModel* m_proxy;
    bool m_syncing = false;
};

} // namespace kage::studio::ui
