#pragma once

#include <QString>
#include <QTreeWidget>
#include <QWidget>

class QLineEdit;
class QMimeData;

namespace kage::studio::model {
class Document;
}

namespace kage::studio::ui {

/** The MIME type of a template being dragged; its payload is the template's name as UTF-8
 * (`Base/Guard`). */
inline constexpr const char* kTemplateMimeType = "application/x-kage-template";

/**
 * The project and package browser: the project's packages, each with its assets grouped by kind
 * (scenes, templates, behaviours, meshes, materials, textures, sounds, scripts, shaders), and a
 * filter. Double-clicking a scene asks to open it, a template to edit it; any other asset is
 * described in the log (its file, size and, for a mesh, its triangle count). Templates can be
 * dragged into the viewport (MIME kTemplateMimeType), which places an instance where it is
 * dropped.
 */
class ProjectBrowser : public QWidget {
    Q_OBJECT
public:
    explicit ProjectBrowser(model::Document& document, QWidget* parent = nullptr);

    QTreeWidget* view() const { return m_tree; }
    QLineEdit* filter() const { return m_filter; }
    /** The item of an asset (`SilenceOfNight/scenes/Village.kscene`, or a template's name), or
     * null. */
    QTreeWidgetItem* findItem(const QString& packagePath) const;
    /** What a double-click on the item does. */
    void activate(QTreeWidgetItem* item);
    /** The drag payload of a template. */
    static QMimeData* templateMimeData(const QString& templateName);
    /** A line about an asset: its kind, file and size (and triangles of a mesh). */
    QString describe(const QString& packagePath, const QString& kind) const;
    /** Rebuilds the tree from the document's project and templates. */
    void reload();

    enum Role { PathRole = Qt::UserRole + 1, KindRole };

Q_SIGNALS:
    void openSceneRequested(const QString& packagePath);
    void editTemplateRequested(const QString& templateName);
    void statusMessage(const QString& message);

private:
    void applyFilter();

    model::Document& m_document;
    QLineEdit* m_filter = nullptr;
    QTreeWidget* m_tree = nullptr;
};

} // namespace kage::studio::ui
