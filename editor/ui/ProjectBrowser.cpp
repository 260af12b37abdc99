#include "editor/ui/ProjectBrowser.h"

#include "editor/model/Document.h"
#include "editor/model/Text.h"

#include "runtime/core/Log.h"
#include "runtime/geometry/MeshImport.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QLineEdit>
#include <QLocale>
#include <QMimeData>
#include <QVBoxLayout>

namespace kage::studio::ui {

namespace {

struct Kind {
    const char* id; // the package folder
    const char* title;
    std::vector<std::string> extensions;
};

const std::vector<Kind>& kinds() {
    static const std::vector<Kind> list{
        {"scenes", "Scenes", {".kscene"}},
        {"templates", "Templates", {}}, // from the template library (new ones before they are saved
                                        // too)
        {"behaviours", "Behaviours", {}},
        {"meshes", "Meshes", {}},
        {"materials", "Materials", {}},
        {"textures", "Textures", {}},
        {"sounds", "Sounds", {}},
        {"scripts", "Scripts", {}},
        {"shaders", "Shaders", {}},
    };
    return list;
}

/** The tree, starting drags of templates with the template MIME type. */
class BrowserTree : public QTreeWidget {
public:
    using QTreeWidget::QTreeWidget;

protected:
    QStringList mimeTypes() const override { return {QString::fromLatin1(kTemplateMimeType)}; }
    QMimeData*
    mimeData(const QList<QTreeWidgetItem*> items) const override { // Qt 5 takes the list by value
        for (QTreeWidgetItem* item : items)
            if (item->data(0, ProjectBrowser::KindRole).toString() == QLatin1String("templates"))
                return ProjectBrowser::templateMimeData(
                    item->data(0, ProjectBrowser::PathRole).toString());
        return nullptr;
    }
};

} // namespace

ProjectBrowser::ProjectBrowser(model::Document& document, QWidget* parent)
    : QWidget(parent), m_document(document) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    m_filter = new QLineEdit(this);
    m_filter->setPlaceholderText(tr("Filter assets…"));
    m_filter->setClearButtonEnabled(true);
    layout->addWidget(m_filter);
    m_tree = new BrowserTree(this);
    m_tree->setHeaderHidden(true);
    m_tree->setDragEnabled(true);
    m_tree->setDragDropMode(QAbstractItemView::DragOnly);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setObjectName("projectBrowserTree");
    layout->addWidget(m_tree);
    connect(m_filter, &QLineEdit::textChanged, this, &ProjectBrowser::applyFilter);
    connect(m_tree, &QTreeWidget::itemActivated, this,
            [this](QTreeWidgetItem* item) { activate(item); });
    connect(&m_document, &model::Document::opened, this, &ProjectBrowser::reload);
    connect(&m_document, &model::Document::templatesChanged, this, &ProjectBrowser::reload);
    reload();
}

QMimeData* ProjectBrowser::templateMimeData(const QString& templateName) {
    auto* data = new QMimeData;
    data->setData(QString::fromLatin1(kTemplateMimeType), templateName.toUtf8());
    data->setText(templateName);
    return data;
}

void ProjectBrowser::reload() {
    m_tree->clear();
    if (!m_document.isOpen()) return;
    const io::PackageFileSystem& files = m_document.files();
    std::vector<std::string> templateNames = m_document.templates().names();
    for (const std::string& package : m_document.project().packages) {
        auto* packageItem = new QTreeWidgetItem(m_tree, {toQt(package)});
        packageItem->setFlags(Qt::ItemIsEnabled);
        QFont bold = packageItem->font(0);
        bold.setBold(true);
        packageItem->setFont(0, bold);
        if (auto folder = files.packageFolder(package)) packageItem->setToolTip(0, toQt(*folder));
        for (const Kind& kind : kinds()) {
            QStringList entries;
            if (QLatin1String(kind.id) == QLatin1String("templates")) {
                for (const std::string& name : templateNames)
                    if (name.substr(0, name.find('/')) == package) entries << toQt(name);
            } else {
                for (const std::string& path : files.list(package + "/" + kind.id, kind.extensions))
                    entries << toQt(path);
            }
            if (entries.isEmpty()) continue;
            auto* kindItem = new QTreeWidgetItem(
                packageItem, {QStringLiteral("%1 (%2)").arg(kind.title).arg(entries.size())});
            kindItem->setFlags(Qt::ItemIsEnabled);
            for (const QString& path : entries) {
                QString shown = path.section(
                    QLatin1Char('/'), QLatin1String(kind.id) == QLatin1String("templates") ? 1 : 2);
                auto* item = new QTreeWidgetItem(kindItem, {shown});
                item->setData(0, PathRole, path);
                item->setData(0, KindRole, QString::fromLatin1(kind.id));
                Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
                if (QLatin1String(kind.id) == QLatin1String("templates")) {
                    flags |= Qt::ItemIsDragEnabled;
                    const scene::EntityTemplate* t = m_document.templates().find(toStd(path));
                    QString tip = path;
                    if (t && !t->description.empty())
                        tip += QLatin1Char('\n') + toQt(t->description);
                    if (t && !t->complete) {
                        tip += tr("\n(a parent only: not placeable)");
                        item->setForeground(
                            0, m_tree->palette().brush(QPalette::Disabled, QPalette::Text));
                    } else {
                        tip += tr("\nDrag into the viewport to place one; double-click to edit.");
                    }
                    item->setToolTip(0, tip);
                } else if (auto file = files.tryResolve(toStd(path))) {
                    item->setToolTip(0, toQt(*file));
                }
                item->setFlags(flags);
            }
        }
        packageItem->setExpanded(
            package == m_document.project().packages.back() ||
            m_document.scenePackagePath().startsWith(toQt(package) + QLatin1Char('/')));
    }
    applyFilter();
}

QTreeWidgetItem* ProjectBrowser::findItem(const QString& packagePath) const {
    for (QTreeWidgetItemIterator it(m_tree); *it; ++it)
        if ((*it)->data(0, PathRole).toString() == packagePath) return *it;
    return nullptr;
}

void ProjectBrowser::applyFilter() {
    QString text = m_filter->text().trimmed();
    for (int p = 0; p < m_tree->topLevelItemCount(); ++p) {
        QTreeWidgetItem* package = m_tree->topLevelItem(p);
        bool packageShown = false;
        for (int k = 0; k < package->childCount(); ++k) {
            QTreeWidgetItem* kind = package->child(k);
            bool kindShown = false;
            for (int i = 0; i < kind->childCount(); ++i) {
                QTreeWidgetItem* item = kind->child(i);
                bool shown = text.isEmpty() ||
                             item->data(0, PathRole).toString().contains(text, Qt::CaseInsensitive);
                item->setHidden(!shown);
                kindShown = kindShown || shown;
            }
            kind->setHidden(!kindShown);
            if (!text.isEmpty() && kindShown) kind->setExpanded(true);
            packageShown = packageShown || kindShown;
        }
        package->setHidden(!packageShown);
        if (!text.isEmpty() && packageShown) package->setExpanded(true);
    }
}

QString ProjectBrowser::describe(const QString& packagePath, const QString& kind) const {
    auto file = m_document.files().tryResolve(toStd(packagePath));
    if (!file) return tr("%1: not found").arg(packagePath);
    QFileInfo info(toQt(*file));
    QString line = tr("%1 %2: %3, %4")
                       .arg(kind, packagePath, info.absoluteFilePath(),
                            QLocale().formattedDataSize(info.size()));
    if (kind == QLatin1String("meshes")) {
        core::Diagnostics diagnostics;
        if (auto mesh = geometry::importMesh(*file, diagnostics))
            line += tr(", %1 triangles, %2 vertices")
                        .arg(mesh->triangleCount())
                        .arg(mesh->vertexCount());
        else
            line += tr(" (does not import: %1)").arg(toQt(diagnostics.toString()).trimmed());
    }
    return line;
}

void ProjectBrowser::activate(QTreeWidgetItem* item) {
    if (!item) return;
    QString path = item->data(0, PathRole).toString();
    QString kind = item->data(0, KindRole).toString();
    if (path.isEmpty()) return;
    if (kind == QLatin1String("scenes")) {
        Q_EMIT openSceneRequested(path);
        return;
    }
    if (kind == QLatin1String("templates")) {
        Q_EMIT editTemplateRequested(path);
        return;
    }
    QString line = describe(path, kind);
    core::log(core::LogLevel::Info, "studio", toStd(line));
    Q_EMIT statusMessage(line);
}

} // namespace kage::studio::ui
