#pragma once

#include "editor/model/Document.h"

#include <QImage>
#include <QMainWindow>

class QAction;
class QDockWidget;
class QMenu;

namespace kage::studio::viewport {
class SceneViewport;
}

namespace kage::studio::ui {

class ConsoleView;
class Inspector;
class LogView;
class Outliner;

/**
 * Kage Studio's main window: the viewport in the middle, dockable Outliner, Inspector, Log and
 * Console panels around it (their layout remembered with QSettings), menus, a toolbar, a status
 * bar and the shortcuts (Ctrl+Z, Ctrl+Shift+Z, Ctrl+S, Del, Ctrl+D, F, F2). Every edit goes
 * through the document's undo stack; the title's modified marker follows its clean state, and
 * closing with unsaved changes asks first.
 */
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    bool openProject(const QString& project, QString* error = nullptr);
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

    model::Document m_document;
    Outliner* m_outliner = nullptr;
    Inspector* m_inspector = nullptr;
    LogView* m_log = nullptr;
    ConsoleView* m_console = nullptr;
    viewport::SceneViewport* m_viewport = nullptr;
    QMenu* m_viewMenu = nullptr;
    QMenu* m_templateMenu = nullptr;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QAction* m_play = nullptr;
};

} // namespace kage::studio::ui
