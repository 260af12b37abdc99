#include "editor/ui/MainWindow.h"

#include "editor/model/SceneConsole.h"
#include "editor/model/Text.h"
#include "editor/ui/CommandPalette.h"
#include "editor/ui/ConsoleView.h"
#include "editor/ui/Inspector.h"
#include "editor/ui/LodPanel.h"
#include "editor/ui/LogView.h"
#include "editor/ui/Outliner.h"
#include "editor/ui/ProjectBrowser.h"
#include "editor/ui/TemplateEditor.h"
#include "editor/viewport/SceneViewport.h"

#include "runtime/core/Log.h"
#include "runtime/engine/Engine.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDateTime>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPainter>
#include <QSettings>
#include <QStatusBar>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>

namespace kage::studio::ui {

namespace {
constexpr int kLayoutVersion = 2; // bump when the docks change, so an old saved layout is ignored
constexpr int kRecentProjects = 8;

/** The viewport's W/E/R tools, once it offers them (SceneViewport::toolActions()). */
template <class View> QList<QAction*> toolActionsOf(View* view) {
    if constexpr (requires { view->toolActions(); })
        return view->toolActions();
    else
        return {};
}

/** Colours the viewport by LOD at a distance, once it offers it (SceneViewport::setLodPreview()).
 */
template <class View> bool setLodPreviewOf(View* view, std::optional<double> distance) {
    if constexpr (requires { view->setLodPreview(distance); }) {
        view->setLodPreview(distance);
        return true;
    } else {
        return false;
    }
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_document(engine::registerBuiltinModules) {
    setObjectName("KageStudioMainWindow");
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
    m_viewport = new viewport::SceneViewport(m_document, this);
    setCentralWidget(m_viewport);
    m_autosave = std::make_unique<model::Autosave>(m_document);
    connect(m_autosave.get(), &model::Autosave::autosaved, this, [this](const QString& file) {
        statusBar()->showMessage(tr("Autosaved to %1").arg(file), 3000);
    });
    createDocks();
    createActions();
    statusBar()->showMessage(tr("Ready"));

    connect(&m_document, &model::Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(&m_document, &model::Document::opened, this, [this] {
        updateTitle();
        updateTemplateMenu();
    });
    connect(&m_document, &model::Document::saved, this, &MainWindow::updateTitle);
    connect(&m_document, &model::Document::selectionChanged, this, [this] {
        const QStringList& selection = m_document.selection();
        if (selection.size() == 1)
            statusBar()->showMessage(tr("Selected %1").arg(selection.front()), 3000);
        else if (selection.size() > 1)
            statusBar()->showMessage(tr("%1 entities selected").arg(selection.size()), 3000);
    });
    for (auto* source : {static_cast<QObject*>(m_outliner), static_cast<QObject*>(m_inspector),
                         static_cast<QObject*>(m_browser), static_cast<QObject*>(m_templateEditor),
                         static_cast<QObject*>(m_lod)})
        connect(source, SIGNAL(statusMessage(QString)), statusBar(), SLOT(showMessage(QString)));

    resize(1400, 860);
    // The first layout: the 3D view gets most of the window.
    resizeDocks({findChild<QDockWidget*>("outlinerDock"), findChild<QDockWidget*>("inspectorDock")},
                {270, 440}, Qt::Horizontal);
    resizeDocks({findChild<QDockWidget*>("logDock")}, {170}, Qt::Vertical);
    QSettings settings;
    restoreGeometry(settings.value("mainWindow/geometry").toByteArray());
    restoreState(settings.value("mainWindow/state").toByteArray(), kLayoutVersion);
    updateTitle();
}

MainWindow::~MainWindow() {
    // The panels and the viewport use m_document: they go first, while it still exists.
    // QWidget's destructor would delete them after the members, and hiding them on the way
    // sends events the viewport answers by asking the (destroyed) document.
    for (QWidget* child : findChildren<QWidget*>(QString(), Qt::FindDirectChildrenOnly))
        delete child;
}

void MainWindow::createDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* content,
                       Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name); // saveState() finds docks by object name
        d->setWidget(content);
        addDockWidget(area, d);
        return d;
    };
    m_outliner = new Outliner(m_document, this);
    m_inspector = new Inspector(m_document, this);
    m_log = new LogView(this);
    m_console = new ConsoleView(m_document, this);
    m_browser = new ProjectBrowser(m_document, this);
    m_templateEditor = new TemplateEditor(m_document, this);
    m_lod = new LodPanel(m_document, this);
    m_lod->setPreviewHandler([this](std::optional<double> distance) {
        if (!setLodPreviewOf(m_viewport, distance))
            statusBar()->showMessage(tr("The viewport has no LOD preview in this build"), 3000);
    });
    QDockWidget* outliner =
        dock(tr("Outliner"), "outlinerDock", m_outliner, Qt::LeftDockWidgetArea);
    QDockWidget* project = dock(tr("Project"), "projectDock", m_browser, Qt::LeftDockWidgetArea);
    tabifyDockWidget(outliner, project);
    outliner->raise();
    QDockWidget* inspector =
        dock(tr("Inspector"), "inspectorDock", m_inspector, Qt::RightDockWidgetArea);
    inspector->setMinimumWidth(380);
    QDockWidget* templates =
        dock(tr("Templates"), "templatesDock", m_templateEditor, Qt::RightDockWidgetArea);
    QDockWidget* lod = dock(tr("LOD"), "lodDock", m_lod, Qt::RightDockWidgetArea);
    tabifyDockWidget(inspector, templates);
    tabifyDockWidget(templates, lod);
    inspector->raise();
    QDockWidget* log = dock(tr("Log"), "logDock", m_log, Qt::BottomDockWidgetArea);
    QDockWidget* console = dock(tr("Console"), "consoleDock", m_console, Qt::BottomDockWidgetArea);
    tabifyDockWidget(log, console);
    log->raise();

    connect(m_browser, &ProjectBrowser::openSceneRequested, this, [this](const QString& path) {
        QString error;
        if (!openScene(path, &error) && !error.isEmpty())
            QMessageBox::warning(this, tr("Open scene"), error);
    });
    connect(m_browser, &ProjectBrowser::editTemplateRequested, this,
            [this, templates](const QString& name) {
                m_templateEditor->showTemplate(name);
                templates->show();
                templates->raise();
            });
    m_palette = new CommandPalette(this);
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Project…"), this, [this] {
        if (!confirmDiscard()) return;
        QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(),
                                                    tr("Kage projects (*.kproject)"));
        QString error;
        if (!path.isEmpty() && !openProject(path, &error))
            QMessageBox::warning(this, tr("Open project"), error);
    });
    open->setShortcut(QKeySequence::Open);
    QAction* saveAction = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+S")));
    saveAction->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
    file->addSeparator();
    m_recentMenu = file->addMenu(tr("&Recent Projects"));
    updateRecentMenu();
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    m_editMenu = edit;
    model::UndoStack& undo = m_document.undoStack();
    m_undo = edit->addAction(tr("&Undo"), &undo, &model::UndoStack::undo);
    m_undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
    m_undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    m_redo = edit->addAction(tr("&Redo"), &undo, &model::UndoStack::redo);
    m_redo->setShortcuts(
        {QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
    m_redo->setIcon(style()->standardIcon(QStyle::SP_ArrowForward));
    auto updateUndo = [this] {
        model::UndoStack& stack = m_document.undoStack();
        m_undo->setEnabled(stack.canUndo());
        m_redo->setEnabled(stack.canRedo());
        m_undo->setText(stack.canUndo() ? tr("&Undo %1").arg(stack.undoText()) : tr("&Undo"));
        m_redo->setText(stack.canRedo() ? tr("&Redo %1").arg(stack.redoText()) : tr("&Redo"));
    };
    connect(&undo, &model::UndoStack::indexChanged, this, updateUndo);
    updateUndo();
    edit->addSeparator();
    m_templateMenu = edit->addMenu(tr("&Create from Template"));
    m_templateMenu->setIcon(style()->standardIcon(QStyle::SP_FileDialogNewFolder));
    QAction* duplicate = edit->addAction(tr("&Duplicate"), this, [this] {
        QStringList created = m_document.duplicateEntities(m_document.selection());
        if (!created.isEmpty()) m_document.setSelection(created);
    });
    duplicate->setShortcut(QKeySequence(QStringLiteral("Ctrl+D")));
    QAction* remove = edit->addAction(
        tr("De&lete"), this, [this] { m_document.removeEntities(m_document.selection()); });
    remove->setShortcut(QKeySequence::Delete);
    remove->setIcon(style()->standardIcon(QStyle::SP_TrashIcon));
    QAction* rename = edit->addAction(tr("Re&name"), this, [this] { m_outliner->renameCurrent(); });
    rename->setShortcut(QKeySequence(Qt::Key_F2));
    auto updateSelectionActions = [this, duplicate, remove, rename] {
        bool any = !m_document.selection().isEmpty();
        duplicate->setEnabled(any);
        remove->setEnabled(any);
        rename->setEnabled(m_document.selection().size() == 1);
    };
    connect(&m_document, &model::Document::selectionChanged, this, updateSelectionActions);
    updateSelectionActions();

    m_viewMenu = menuBar()->addMenu(tr("&View"));
    QAction* focus = m_viewMenu->addAction(tr("&Focus Selection"));
    focus->setShortcut(QKeySequence(Qt::Key_F));
    connect(focus, &QAction::triggered, m_viewport, &viewport::SceneViewport::focusSelection);
    QAction* palette =
        m_viewMenu->addAction(tr("Command &Palette…"), this, &MainWindow::showCommandPalette);
    palette->setShortcut(QKeySequence(QStringLiteral("Ctrl+P")));
    palette->setShortcutContext(Qt::WindowShortcut);
    m_viewMenu->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        m_viewMenu->addAction(dock->toggleViewAction());

    QMenu* playMenu = menuBar()->addMenu(tr("&Play"));
    m_play = playMenu->addAction(tr("&Play"));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setEnabled(false);
    m_play->setToolTip(
        tr("Play in editor is not available: the studio cannot run the level yet (use kage play)"));
    m_play->setStatusTip(m_play->toolTip());
    playMenu->setToolTipsVisible(true);

    QToolBar* tools = addToolBar(tr("Main"));
    tools->setObjectName("mainToolBar");
    tools->addAction(saveAction);
    tools->addAction(m_undo);
    tools->addAction(m_redo);
    tools->addSeparator();
    auto* create = new QToolButton(tools);
    create->setMenu(m_templateMenu);
    create->setPopupMode(QToolButton::InstantPopup);
    create->setText(tr("Create"));
    create->setIcon(m_templateMenu->icon());
    create->setToolTip(tr("Create an entity from a template"));
    create->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    tools->addWidget(create);
    tools->addAction(duplicate);
    tools->addAction(remove);
    tools->addAction(focus);
    if (QList<QAction*> viewTools = toolActionsOf(m_viewport); !viewTools.isEmpty()) {
        tools->addSeparator();
        for (QAction* action : viewTools)
            tools->addAction(action);
    }
    tools->addSeparator();
    tools->addAction(m_play);
    m_tools = tools;
}

QStringList MainWindow::recentProjects() {
    return QSettings().value(QStringLiteral("recentProjects")).toStringList();
}

void MainWindow::rememberProject(const QString& project) {
    QString file = QFileInfo(project).absoluteFilePath();
    QStringList recent = recentProjects();
    recent.removeAll(file);
    recent.prepend(file);
    while (recent.size() > kRecentProjects)
        recent.removeLast();
    QSettings().setValue(QStringLiteral("recentProjects"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu() {
    if (!m_recentMenu) return;
    m_recentMenu->clear();
    QStringList recent = recentProjects();
    for (const QString& project : recent) {
        m_recentMenu->addAction(QFileInfo(project).completeBaseName() + QStringLiteral("  (") +
                                    project + QLatin1Char(')'),
                                this, [this, project] {
                                    if (!confirmDiscard()) return;
                                    QString error;
                                    if (!openProject(project, &error))
                                        QMessageBox::warning(this, tr("Open project"), error);
                                });
    }
    if (recent.isEmpty())
        m_recentMenu->addAction(tr("(none yet)"))->setEnabled(false);
    else {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear"), this, [this] {
            QSettings().remove(QStringLiteral("recentProjects"));
            updateRecentMenu();
        });
    }
}

void MainWindow::showCommandPalette() {
    std::vector<CommandPalette::Entry> entries;
    // The window's actions, by their menu path.
    std::function<void(QMenu*, const QString&)> addMenu = [&](QMenu* menu, const QString& path) {
        for (QAction* action : menu->actions()) {
            if (action->isSeparator()) continue;
            QString text = action->text().remove(QLatin1Char('&'));
            if (action->menu()) {
                addMenu(action->menu(), path + text + QStringLiteral(" › "));
                continue;
            }
            if (!action->isEnabled() || text.isEmpty()) continue;
            QString shortcut = action->shortcut().toString(QKeySequence::NativeText);
            entries.push_back(
                {path + text +
                     (shortcut.isEmpty() ? QString() : QStringLiteral("  (%1)").arg(shortcut)),
                 tr("Action"), [action] { action->trigger(); }});
        }
    };
    for (QAction* top : menuBar()->actions())
        if (top->menu() && top->menu() != m_templateMenu)
            addMenu(top->menu(), top->text().remove(QLatin1Char('&')) + QStringLiteral(" › "));
    for (const QString& name : m_document.placeableTemplates())
        entries.push_back({tr("Create %1").arg(name), tr("Template"),
                           [this, name] { createFromTemplate(name); }});
    for (const std::string& name : m_document.scene().entityNames()) {
        QString entity = toQt(name);
        entries.push_back({tr("Select %1").arg(entity), tr("Entity"), [this, entity] {
                               m_document.setSelection({entity});
                               m_viewport->focusSelection();
                           }});
    }
    // Console lines for the selected entity: read a property, run a command without arguments.
    auto runLine = [this](const QString& line) {
        model::SceneConsole console(m_document);
        model::ConsoleOutput output = console.execute(line);
        core::log(output.ok ? core::LogLevel::Info : core::LogLevel::Warning, "console",
                  toStd(line) + (output.text.isEmpty() ? "" : ": " + toStd(output.text)));
        statusBar()->showMessage(output.text.isEmpty() ? line : output.text, 5000);
    };
    QString current = m_document.currentEntity();
    for (const model::ComponentInfo& c : m_document.components(current)) {
        if (!c.type) continue;
        for (const scene::PropertyDesc& p : c.type->properties) {
            QString line = QStringLiteral("%1.%2.%3").arg(current, c.name, toQt(p.name));
            entries.push_back({line, tr("Console"), [runLine, line] { runLine(line); }});
        }
        for (const scene::CommandDesc& command : c.type->commands) {
            QString line = QStringLiteral("%1.%2.%3").arg(current, c.name, toQt(command.name));
            if (command.args.empty())
                entries.push_back(
                    {line, tr("Console command"), [runLine, line] { runLine(line); }});
        }
    }
    m_palette->setEntries(std::move(entries));
    m_palette->setFallback(runLine);
    m_palette->field()->clear();
    QRect area = geometry();
    m_palette->move(area.center().x() - m_palette->width() / 2, area.top() + 80);
    m_palette->show();
    m_palette->raise();
    m_palette->activateWindow();
    m_palette->field()->setFocus();
}

void MainWindow::updateTemplateMenu() {
    m_templateMenu->clear();
    QMap<QString, QMenu*> packages;
    for (const QString& name : m_document.placeableTemplates()) {
        QString package = name.section('/', 0, 0);
        if (!packages.contains(package)) packages[package] = m_templateMenu->addMenu(package);
        packages[package]->addAction(name.section('/', 1), this,
                                     [this, name] { createFromTemplate(name); });
    }
}

void MainWindow::createFromTemplate(const QString& templateName) {
    QString error;
    QString name = m_document.createEntity(templateName, &error);
    if (name.isEmpty())
        statusBar()->showMessage(error);
    else
        m_document.setSelection({name});
}

bool MainWindow::openProject(const QString& project, QString* error) {
    if (!m_document.openProject(project, {}, error)) return false;
    statusBar()->showMessage(tr("Opened %1 (%2 entities)")
                                 .arg(m_document.scenePackagePath())
                                 .arg(m_document.scene().size()),
                             5000);
    rememberProject(m_document.projectFile());
    offerRecovery();
    return true;
}

bool MainWindow::openScene(const QString& scenePath, QString* error) {
    if (scenePath == m_document.scenePackagePath()) return true;
    if (!confirmDiscard()) return false;
    if (!m_document.openScene(scenePath, error)) return false;
    statusBar()->showMessage(
        tr("Opened %1 (%2 entities)").arg(scenePath).arg(m_document.scene().size()), 5000);
    offerRecovery();
    return true;
}

void MainWindow::offerRecovery() {
    if (!m_autosave->hasRecovery()) return;
    auto kept = m_autosave->readRecovery();
    if (!kept) {
        core::log(core::LogLevel::Warning, "studio",
                  "the autosave " + toStd(m_autosave->recoveryFile()) +
                      " cannot be read; it is left where it is");
        return;
    }
    QString answer = qEnvironmentVariable("KAGE_STUDIO_RECOVERY");
    if (answer == QLatin1String("ignore")) return; // kept for a later session
    bool accept = answer == QLatin1String("accept");
    if (answer != QLatin1String("accept") && answer != QLatin1String("decline")) {
        const QString when = m_autosave->recoveryTime().toString(Qt::ISODate);
        QMessageBox box(
            QMessageBox::Question, tr("Recover unsaved changes"),
            kept->discarded
                ? tr("When %1 was last closed (%2) you chose not to save its changes; they were "
                     "kept all the same.\n\nRecover them? (Declining deletes them.)")
                      .arg(m_document.scenePackagePath(), when)
                : tr("Kage Studio did not save %1 the last time: changes were autosaved at "
                     "%2.\n\nRecover them? (Declining deletes the autosave.)")
                      .arg(m_document.scenePackagePath(), when),
            QMessageBox::Yes | QMessageBox::No, this);
        box.setObjectName("recoveryQuestion");
        box.setDefaultButton(kept->discarded ? QMessageBox::No : QMessageBox::Yes);
        box.setDetailedText(m_autosave->recoveryFile());
        accept = box.exec() == QMessageBox::Yes;
    }
    if (!accept) {
        m_autosave->discardRecovery();
        core::log(core::LogLevel::Info, "studio",
                  "recovery of " + toStd(m_document.scenePackagePath()) + " declined");
        return;
    }
    QString error;
    if (!m_document.applyRecovery(kept->scene, &error, kept->templates)) {
        QMessageBox::warning(this, tr("Recover unsaved changes"),
                             error + tr("\n\nThe autosave is kept (%1); the first autosave of "
                                        "this session moves it aside rather than over it.")
                                         .arg(m_autosave->recoveryFile()));
        return;
    }
    m_autosave->adoptRecovery();
    core::log(core::LogLevel::Info, "studio",
              "recovered autosaved changes of " + toStd(m_document.scenePackagePath()) + " from " +
                  toStd(m_autosave->recoveryFile()));
    statusBar()->showMessage(tr("Recovered autosaved changes; save to keep them"), 8000);
}

void MainWindow::updateTitle() {
    QString scene = m_document.isOpen() ? m_document.scenePackagePath() : tr("no scene");
    QString project = m_document.isOpen() ? toQt(m_document.project().name) : QString();
    setWindowTitle(QStringLiteral("%1[*] — %2 — Kage Studio").arg(scene, project));
    setWindowModified(m_document.isModified());
}

bool MainWindow::save() {
    QString error;
    if (!m_document.save(&error)) {
        QMessageBox::critical(this, tr("Save"), error);
        return false;
    }
    statusBar()->showMessage(tr("Saved %1").arg(m_document.sceneFile()), 5000);
    return true;
}

bool MainWindow::confirmDiscard() {
    if (!m_document.isModified()) return true;
    auto answer = QMessageBox::question(
        this, tr("Unsaved changes"),
        tr("%1 has unsaved changes. Save them?").arg(m_document.scenePackagePath()),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    if (answer != QMessageBox::Discard) return false;
    // A recovery survives a clean quit; marked, so the next start does not push it back.
    m_autosave->keepDiscarded();
    return true;
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!confirmDiscard()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue("mainWindow/geometry", saveGeometry());
    settings.setValue("mainWindow/state", saveState(kLayoutVersion));
    event->accept();
}

QImage MainWindow::screenshot() {
    // Widgets made since the last event round (a rebuilt inspector) are shown by queued events.
    QCoreApplication::sendPostedEvents();
    QCoreApplication::processEvents();
    QImage image = grab().toImage();
    // The GL view drawn from its own framebuffer, where the window grab might leave it blank.
    QImage view = m_viewport->grabFrame();
    if (!view.isNull()) {
        QPainter painter(&image);
        QPoint at = m_viewport->renderWidget()->mapTo(this, QPoint(0, 0));
        painter.drawImage(QRect(at, m_viewport->renderWidget()->size()), view);
    }
    return image;
}

} // namespace kage::studio::ui
