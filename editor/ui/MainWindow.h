#pragma once

#include "editor/model/Autosave.h"
#include "editor/model/Document.h"

#include <QImage>
#include <QMainWindow>

#include <memory>

class QAction;
class QDockWidget;
class QMenu;
class QToolBar;

namespace kage::studio::viewport {
class SceneViewport;
}

namespace kage::studio::ui {

class CommandPalette;
class ConsoleView;
class Inspector;
class LodPanel;
class LogView;
class Outliner;
class ProjectBrowser;
class TemplateEditor;

/**
 * Kage Studio's main window: the viewport in the middle, dockable Project, Outliner, Inspector,
 * Templates, LOD, Log and Console panels around it (their layout remembered with QSettings),
 * menus with recent projects, a toolbar (with the viewport's tools when it offers them), a status
 * bar and the shortcuts (Ctrl+Z, Ctrl+Shift+Z, Ctrl+S, Del, Ctrl+D, F, F2, Ctrl+P for the command
 * palette). Every edit goes through the document's undo stack; the title's modified marker
 * follows its clean state, and closing with unsaved changes asks first. The document is
 * autosaved to a recovery file (model::Autosave); opening a scene that has one offers to recover
 * it — a dialog, or the environment's KAGE_STUDIO_RECOVERY=accept|decline|ignore.
 */
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openProject(const QString& project, QString* error = nullptr);
    /** Opens another scene of the project (asking about unsaved changes first); false when not. */
    bool openScene(const QString& scenePath, QString* error = nullptr);
    ProjectBrowser* projectBrowser() const { return m_browser; }
    TemplateEditor* templateEditor() const { return m_templateEditor; }
    LodPanel* lodPanel() const { return m_lod; }
    CommandPalette* commandPalette() const { return m_palette; }
    model::Autosave& autosave() { return *m_autosave; }
    /** Fills the palette with what can be done now and shows it (Ctrl+P). */
    void showCommandPalette();
    /** Projects opened before, most recent first (QSettings `recentProjects`). */
    static QStringList recentProjects();
    QMenu* recentMenu() const { return m_recentMenu; }
    model::Document& document() { return m_document; }
    Outliner* outliner() const { return m_outliner; }
    Inspector* inspector() const { return m_inspector; }
    LogView* logView() const { return m_log; }
    ConsoleView* console() const { return m_console; }
    viewport::SceneViewport* sceneViewport() const { return m_viewport; }
    QAction* playAction() const { return m_play; }

    bool save();
    /** The whole window as a user sees it, the 3D view included. */
    QImage screenshot();

protected:
    void closeEvent(QCloseEvent* event) override;

private:
    void createActions();
    void createDocks();
    void updateTitle();
    void updateTemplateMenu();
    void createFromTemplate(const QString& templateName);
    /** Asks what to do with unsaved changes; false when the user cancels. */
    bool confirmDiscard();
    /** After opening: offers the recovery file left by a session that did not save. */
    void offerRecovery();
    void rememberProject(const QString& project);
    void updateRecentMenu();

    model::Document m_document;
    Outliner* m_outliner = nullptr;
    Inspector* m_inspector = nullptr;
    LogView* m_log = nullptr;
    ConsoleView* m_console = nullptr;
    ProjectBrowser* m_browser = nullptr;
    TemplateEditor* m_templateEditor = nullptr;
    LodPanel* m_lod = nullptr;
    CommandPalette* m_palette = nullptr;
    std::unique_ptr<model::Autosave> m_autosave;
    QMenu* m_recentMenu = nullptr;
    QMenu* m_editMenu = nullptr;
    QToolBar* m_tools = nullptr;
    viewport::SceneViewport* m_viewport = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_templateMenu = nullptr;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QAction* m_play = nullptr;
};

} // namespace kage::studio::ui
