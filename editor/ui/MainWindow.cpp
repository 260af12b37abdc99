#include "editor/ui/MainWindow.h"

#include "editor/ui/ConsoleView.h"
#include "editor/ui/Inspector.h"
#include "editor/ui/LogView.h"
#include "editor/ui/Outliner.h"
#if KAGE_STUDIO_HAS_VIEWPORT
#include "editor/viewport/SceneViewport.h"
#endif

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QLabel>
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
constexpr int kLayoutVersion = 1; // bump when the docks change, so an old saved layout is ignored
}

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent) {
    setObjectName("KageStudioMainWindow");
    setDockOptions(AnimatedDocks | AllowNestedDocks | AllowTabbedDocks);
#if KAGE_STUDIO_HAS_VIEWPORT
    m_viewport = new viewport::SceneViewport(m_document, this);
    setCentralWidget(m_viewport);
#else
    auto* placeholder = new QLabel(tr("The 3D viewport is not part of this build."), this);
    placeholder->setAlignment(Qt::AlignCenter);
    setCentralWidget(placeholder);
#endif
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
        if (selection.size() == 1) statusBar()->showMessage(tr("Selected %1").arg(selection.front()), 3000);
        else if (selection.size() > 1) statusBar()->showMessage(tr("%1 entities selected").arg(selection.size()), 3000);
    });
    for (auto* source : {static_cast<QObject*>(m_outliner), static_cast<QObject*>(m_inspector)})
        connect(source, SIGNAL(statusMessage(QString)), statusBar(), SLOT(showMessage(QString)));

    resize(1400, 860);
    // The first layout: the 3D view gets most of the window.
    resizeDocks({findChild<QDockWidget*>("outlinerDock"), findChild<QDockWidget*>("inspectorDock")}, {250, 440},
                Qt::Horizontal);
    resizeDocks({findChild<QDockWidget*>("logDock")}, {170}, Qt::Vertical);
    QSettings settings;
    restoreGeometry(settings.value("mainWindow/geometry").toByteArray());
    restoreState(settings.value("mainWindow/state").toByteArray(), kLayoutVersion);
    updateTitle();
}

MainWindow::~MainWindow() = default;

void MainWindow::createDocks() {
    auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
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
    dock(tr("Outliner"), "outlinerDock", m_outliner, Qt::LeftDockWidgetArea);
    dock(tr("Inspector"), "inspectorDock", m_inspector, Qt::RightDockWidgetArea)->setMinimumWidth(380);
    QDockWidget* log = dock(tr("Log"), "logDock", m_log, Qt::BottomDockWidgetArea);
    QDockWidget* console = dock(tr("Console"), "consoleDock", m_console, Qt::BottomDockWidgetArea);
    tabifyDockWidget(log, console);
    log->raise();
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(tr("&File"));
    QAction* open = file->addAction(tr("&Open Project…"), this, [this] {
        if (!confirmDiscard()) return;
        QString path = QFileDialog::getOpenFileName(this, tr("Open project"), QString(), tr("Kage projects (*.kproject)"));
        QString error;
        if (!path.isEmpty() && !openProject(path, &error)) QMessageBox::warning(this, tr("Open project"), error);
    });
    open->setShortcut(QKeySequence::Open);
    QAction* saveAction = file->addAction(tr("&Save"), this, [this] { save(); });
    saveAction->setShortcut(QKeySequence(QStringLiteral("Ctrl+S")));
    saveAction->setIcon(style()->standardIcon(QStyle::SP_DialogSaveButton));
    file->addSeparator();
    QAction* quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    model::UndoStack& undo = m_document.undoStack();
    m_undo = edit->addAction(tr("&Undo"), &undo, &model::UndoStack::undo);
    m_undo->setShortcut(QKeySequence(QStringLiteral("Ctrl+Z")));
    m_undo->setIcon(style()->standardIcon(QStyle::SP_ArrowBack));
    m_redo = edit->addAction(tr("&Redo"), &undo, &model::UndoStack::redo);
    m_redo->setShortcuts({QKeySequence(QStringLiteral("Ctrl+Shift+Z")), QKeySequence(QStringLiteral("Ctrl+Y"))});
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
    QAction* remove = edit->addAction(tr("De&lete"), this, [this] { m_document.removeEntities(m_document.selection()); });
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
#if KAGE_STUDIO_HAS_VIEWPORT
    connect(focus, &QAction::triggered, m_viewport, &viewport::SceneViewport::focusSelection);
#else
    focus->setEnabled(false);
#endif
    m_viewMenu->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>()) m_viewMenu->addAction(dock->toggleViewAction());

    QMenu* playMenu = menuBar()->addMenu(tr("&Play"));
    m_play = playMenu->addAction(tr("&Play"));
    m_play->setIcon(style()->standardIcon(QStyle::SP_MediaPlay));
    m_play->setEnabled(false);
    m_play->setToolTip(tr("Play in editor arrives with its own work"));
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
    tools->addSeparator();
    tools->addAction(m_play);
}

void MainWindow::updateTemplateMenu() {
    m_templateMenu->clear();
    QMap<QString, QMenu*> packages;
    for (const QString& name : m_document.placeableTemplates()) {
        QString package = name.section('/', 0, 0);
        if (!packages.contains(package)) packages[package] = m_templateMenu->addMenu(package);
        packages[package]->addAction(name.section('/', 1), this, [this, name] { createFromTemplate(name); });
    }
}

void MainWindow::createFromTemplate(const QString& templateName) {
    QString error;
    QString name = m_document.createEntity(templateName, &error);
    if (name.isEmpty()) statusBar()->showMessage(error);
    else m_document.setSelection({name});
}

bool MainWindow::openProject(const QString& project, QString* error) {
    if (!m_document.openProject(project, {}, error)) return false;
    statusBar()->showMessage(tr("Opened %1 (%2 entities)")
                                 .arg(m_document.scenePackagePath())
                                 .arg(m_document.scene().size()),
                             5000);
    return true;
}

void MainWindow::updateTitle() {
    QString scene = m_document.isOpen() ? m_document.scenePackagePath() : tr("no scene");
    QString project = m_document.isOpen() ? QString::fromStdString(m_document.project().name) : QString();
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
    auto answer = QMessageBox::question(this, tr("Unsaved changes"),
                                        tr("%1 has unsaved changes. Save them?").arg(m_document.scenePackagePath()),
                                        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel,
                                        QMessageBox::Save);
    if (answer == QMessageBox::Save) return save();
    return answer == QMessageBox::Discard;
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
#if KAGE_STUDIO_HAS_VIEWPORT
    // The GL view drawn from its own framebuffer, where the window grab might leave it blank.
    QImage view = m_viewport->grabFrame();
    if (!view.isNull()) {
        QPainter painter(&image);
        QPoint at = m_viewport->renderWidget()->mapTo(this, QPoint(0, 0));
        painter.drawImage(QRect(at, m_viewport->renderWidget()->size()), view);
    }
#endif
    return image;
}

} // namespace kage::studio::ui
