#include "editor/viewport/SceneViewport.h"

#include "editor/model/Document.h"
#include "editor/model/LevelEdits.h"
#include "editor/model/Text.h"
#include "editor/viewport/FlyCamera.h"
#include "editor/viewport/GizmoTool.h"
#include "editor/viewport/PatrolRouteTool.h"
#include "editor/viewport/SceneActors.h"
#include "editor/viewport/SceneOverlays.h"
#include "editor/viewport/SelectTool.h"
#include "editor/viewport/ToolController.h"
#include "editor/viewport/TriggerBoxTool.h"
#include "editor/viewport/ViewportCamera.h"

#include "runtime/core/Log.h"

#include <QAction>
#include <QActionGroup>
#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QSurfaceFormat>
#include <QTimer>
#include <QVBoxLayout>
#include <QVTKOpenGLNativeWidget.h>

#include <vtkCallbackCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <utility>

namespace kage::studio::viewport {

namespace {

using Tool = SceneViewport::Tool;

QVTKOpenGLNativeWidget* makeView(SceneViewport& viewport) {
    auto* layout = new QVBoxLayout(&viewport);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* view = new QVTKOpenGLNativeWidget(&viewport);
    view->setObjectName("vtkView");
    view->setFocusPolicy(Qt::StrongFocus);
    view->installEventFilter(&viewport);
    layout->addWidget(view);
    viewport.setAcceptDrops(true);
    return view;
}

vtkSmartPointer<vtkGenericOpenGLRenderWindow> makeWindow(QVTKOpenGLNativeWidget& view) {
    auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    view.setRenderWindow(window);
    window->SetNumberOfLayers(2);
    return window;
}

vtkSmartPointer<vtkRenderer> makeSceneRenderer(vtkGenericOpenGLRenderWindow& window) {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.09, 0.10, 0.13);
    renderer->SetBackground2(0.22, 0.25, 0.32);
    window.AddRenderer(renderer);
    return renderer;
}

/** The gizmo is drawn over the scene, seen from the scene's camera (copied as each frame starts).
 */
vtkSmartPointer<vtkRenderer> makeGizmoRenderer(vtkGenericOpenGLRenderWindow& window) {
    auto renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->SetLayer(1);
    renderer->InteractiveOff();
    window.AddRenderer(renderer);
    return renderer;
}

} // namespace

/**
 * The viewport's parts, made in drawing order: the VTK widget and window, the scene and gizmo
 * renderers, the camera, the scene's actors and overlays, the tools and their controller, then
 * the actions and the document's signals. It is the tools' host: renders, syncs the tools after
 * edits.
 */
struct SceneViewport::Impl final : ToolHost {
    Impl(SceneViewport& self, model::Document& document);

    void requestRender() override;
    void syncTools() override;
    void syncOverlaysNow() override;

    void renderNow();
    void selectionChanged();
    void entityChanged(const QString& name);
    void observeRendering();
    void makeActions();
    QAction* makeToolAction(const QString& text, const QString& key, Tool tool, const char* name);
    void connectDocument();

    SceneViewport& self;
    model::Document& document;
    QVTKOpenGLNativeWidget* widget;
    vtkSmartPointer<vtkGenericOpenGLRenderWindow> window;
    vtkSmartPointer<vtkRenderer> renderer, gizmoRenderer;
    ViewportCamera camera;
    SceneActors scene;
    SceneOverlays overlays;
    ToolSettings settings;
    ToolContext context;
    PatrolRouteTool routes;
    TriggerBoxTool box;
    GizmoTool gizmo;
    SelectTool select;
    FlyCamera fly;
    ToolController controller;

    bool rendered = false;
    bool openedRebuilt = false;
    bool renderPending = false;
    QActionGroup* toolGroup = nullptr;
    QAction *translateAction = nullptr, *rotateAction = nullptr, *scaleAction = nullptr,
            *snapAction = nullptr, *overlayAction = nullptr, *lodAction = nullptr;
};

SceneViewport::Impl::Impl(SceneViewport& self, model::Document& document)
    : self(self), document(document), widget(makeView(self)), window(makeWindow(*widget)),
      renderer(makeSceneRenderer(*window)), gizmoRenderer(makeGizmoRenderer(*window)),
      camera(*widget, *window, *renderer), scene(document, *renderer, camera),
      overlays(*renderer), context{document, scene, camera, settings, *this}, routes(context),
      box(context, *window->GetInteractor(), *renderer), gizmo(context, *renderer, *gizmoRenderer),
      select(context, *widget, routes), fly(camera, *this),
      controller(*widget, fly, {&routes, &box, &gizmo, &select}, {&gizmo, &routes, &select}) {
    observeRendering();
    makeActions();
    connectDocument();
    if (document.isOpen()) {
        scene.rebuild();
        camera.placeOverview();
        syncTools();
    }
}

void SceneViewport::Impl::observeRendering() {
    vtkNew<vtkCallbackCommand> starting;
    starting->SetClientData(this);
    starting->SetCallback([](vtkObject*, unsigned long, void* impl, void*) {
        auto* d = static_cast<Impl*>(impl);
        d->scene.syncMeshes(d->overlays.lodPreview());
        d->syncOverlaysNow();
        d->gizmo.fitToCamera();
    });
    renderer->AddObserver(vtkCommand::StartEvent, starting);
    vtkNew<vtkCallbackCommand> ended;
    ended->SetClientData(&self);
    ended->SetCallback([](vtkObject*, unsigned long, void* viewport, void*) {
        auto* self = static_cast<SceneViewport*>(viewport);
        self->m_impl->rendered = true;
        Q_EMIT self->frameRendered();
    });
    window->AddObserver(vtkCommand::EndEvent, ended);
}

QAction* SceneViewport::Impl::makeToolAction(const QString& text, const QString& key, Tool tool,
                                             const char* name) {
    auto* action = new QAction(text, &self);
    action->setObjectName(name);
    action->setShortcut(QKeySequence(key));
    action->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    action->setCheckable(true);
    action->setToolTip(QStringLiteral("%1 (%2)").arg(text, key));
    toolGroup->addAction(action);
    self.addAction(action);
    QObject::connect(action, &QAction::triggered, &self, [this, tool] { self.setTool(tool); });
    return action;
}

void SceneViewport::Impl::makeActions() {
    toolGroup = new QActionGroup(&self);
    translateAction = makeToolAction(tr("Translate"), "W", Tool::Translate, "translateTool");
    rotateAction = makeToolAction(tr("Rotate"), "E", Tool::Rotate, "rotateTool");
    scaleAction = makeToolAction(tr("Scale"), "R", Tool::Scale, "scaleTool");
    translateAction->setChecked(true);
    snapAction = new QAction(tr("Snap"), &self);
    snapAction->setObjectName("snapToggle");
    snapAction->setCheckable(true);
    snapAction->setToolTip(
        tr("Snap to the grid, angle and scale steps (Ctrl while dragging inverts)"));
    QObject::connect(snapAction, &QAction::toggled, &self, [this](bool on) { settings.snap = on; });
    self.addAction(snapAction);
    overlayAction = new QAction(tr("Guard perception"), &self);
    overlayAction->setObjectName("perceptionToggle");
    overlayAction->setCheckable(true);
    overlayAction->setChecked(true);
    overlayAction->setToolTip(tr("Show guards' sight cones and hearing radii"));
    QObject::connect(overlayAction, &QAction::toggled, &self,
                     [this](bool on) { self.setPerceptionOverlays(on); });
    self.addAction(overlayAction);
    lodAction = new QAction(tr("LOD preview"), &self);
    lodAction->setObjectName("lodPreviewToggle");
    lodAction->setCheckable(true);
    lodAction->setToolTip(tr(
        "Colour meshes by the LOD level they use at the camera's distance from what it looks at"));
    QObject::connect(lodAction, &QAction::toggled, &self, [this](bool on) {
        self.setLodPreview(on ? std::optional<double>(camera.distance()) : std::nullopt);
    });
    self.addAction(lodAction);
}

void SceneViewport::Impl::connectDocument() {
    QObject::connect(&document, &model::Document::opened, &self, [this] {
        scene.rebuild();
        openedRebuilt = true; // the entitiesChanged that follows needs no second rebuild
        camera.placeOverview();
        syncTools();
        requestRender();
    });
    QObject::connect(&document, &model::Document::entitiesChanged, &self, [this] {
        if (!std::exchange(openedRebuilt, false)) scene.rebuild();
        selectionChanged();
        requestRender();
    });
    QObject::connect(&document, &model::Document::entityChanged, &self,
                     [this](const QString& name) { entityChanged(name); });
    QObject::connect(&document, &model::Document::selectionChanged, &self, [this] {
        selectionChanged();
        requestRender();
    });
}

void SceneViewport::Impl::entityChanged(const QString& name) {
    const Entry* before = scene.find(name);
    std::size_t waypointsBefore = before ? before->waypoints.size() : 0;
    scene.update(name);
    routes.entityChanged(name, waypointsBefore);
    if (!gizmo.dragging()) syncTools();
    requestRender();
}

void SceneViewport::Impl::selectionChanged() {
    QStringList selection = document.selection();
    scene.selectionChanged(selection);
    routes.selectionChanged(selection);
    syncTools();
}

void SceneViewport::Impl::syncTools() {
    QStringList selection = document.selection();
    bool boxShown = box.sync(selection.size() == 1 ? selection.front() : QString());
    gizmo.sync(selection, boxShown);
}

void SceneViewport::Impl::syncOverlaysNow() {
    if (scene.takeBatchesDirty()) overlays.sync(scene.entries(), routes.picked());
}

void SceneViewport::Impl::requestRender() {
    if (renderPending) return;
    renderPending = true;
    QTimer::singleShot(0, &self, [this] { renderNow(); });
}

void SceneViewport::Impl::renderNow() {
    renderPending = false;
    scene.syncMeshes(overlays.lodPreview());
    syncOverlaysNow();
    camera.resetClippingRange();
    if (widget->isVisible())
        window->Render();
    else
        widget->update();
}

SceneViewport::SceneViewport(model::Document& document, QWidget* parent) : QWidget(parent) {
    // In the body, so m_impl is null (not unconstructed) while the view's construction sends its
    // events through eventFilter.
    m_impl = std::make_unique<Impl>(*this, document);
}

SceneViewport::~SceneViewport() {
    m_impl->box.off();
    m_impl->fly.stop();
}

void SceneViewport::setDefaultSurfaceFormat() {
    QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
}

QWidget* SceneViewport::renderWidget() const {
    return m_impl->widget;
}

QImage SceneViewport::grabFrame() {
    m_impl->renderNow(); // what the document and camera are now, not the last frame
    return m_impl->widget->grabFramebuffer();
}

bool SceneViewport::hasRendered() const {
    return m_impl->rendered;
}

QList<QAction*> SceneViewport::toolActions() const {
    const Impl& d = *m_impl;
    return {d.translateAction, d.rotateAction,  d.scaleAction,
            d.snapAction,      d.overlayAction, d.lodAction};
}

SceneViewport::Tool SceneViewport::tool() const {
    return m_impl->settings.tool;
}

void SceneViewport::setTool(Tool tool) {
    Impl& d = *m_impl;
    if (d.gizmo.dragging()) return;
    bool changed = d.settings.tool != tool;
    d.settings.tool = tool;
    (tool == Tool::Translate ? d.translateAction
     : tool == Tool::Rotate  ? d.rotateAction
                             : d.scaleAction)
        ->setChecked(true);
    d.syncTools();
    d.requestRender();
    if (changed) Q_EMIT toolChanged(tool);
}

bool SceneViewport::snapping() const {
    return m_impl->settings.snap;
}
void SceneViewport::setSnapping(bool on) {
    m_impl->snapAction->setChecked(on);
}
double SceneViewport::gridStep() const {
    return m_impl->settings.steps.grid;
}
void SceneViewport::setGridStep(double metres) {
    m_impl->settings.steps.grid = std::max(0.0, metres);
}
double SceneViewport::angleStep() const {
    return m_impl->settings.steps.angle;
}
void SceneViewport::setAngleStep(double degrees) {
    m_impl->settings.steps.angle = std::max(0.0, degrees);
}
double SceneViewport::scaleStep() const {
    return m_impl->settings.steps.scale;
}
void SceneViewport::setScaleStep(double step) {
    m_impl->settings.steps.scale = std::max(0.0, step);
}

bool SceneViewport::perceptionOverlays() const {
    return m_impl->overlays.perceptionShown();
}

void SceneViewport::setPerceptionOverlays(bool visible) {
    Impl& d = *m_impl;
    if (d.overlayAction->isChecked() != visible)
        d.overlayAction->setChecked(visible); // comes back here
    if (d.overlays.perceptionShown() == visible) return;
    d.overlays.setPerceptionShown(visible);
    d.scene.markBatchesDirty();
    d.requestRender();
}

void SceneViewport::setLodPreview(std::optional<double> distance) {
    Impl& d = *m_impl;
    {
        QSignalBlocker block(d.lodAction);
        d.lodAction->setChecked(bool(distance));
    }
    d.scene.markMeshesDirty();
    d.overlays.setLodPreview(distance);
    d.requestRender();
}

std::optional<double> SceneViewport::lodPreview() const {
    return m_impl->overlays.lodPreview();
}

int SceneViewport::previewLodLevel(const QString& entity) const {
    const Entry* entry = m_impl->scene.find(entity);
    return entry ? lodLevel(*entry, m_impl->overlays.lodPreview()) : -1;
}

std::optional<QVector3D> SceneViewport::entityCentre(const QString& entity) const {
    auto c = m_impl->scene.centre(entity);
    if (!c) return std::nullopt;
    return QVector3D(c->x, c->y, c->z);
}

std::optional<QPoint> SceneViewport::worldToScreen(const QVector3D& point) const {
    auto p = m_impl->camera.project(glm::dvec3(point.x(), point.y(), point.z()));
    if (!p) return std::nullopt;
    return p->toPoint();
}

std::optional<QPoint> SceneViewport::entityScreenPosition(const QString& entity) const {
    auto c = m_impl->scene.centre(entity);
    if (!c) return std::nullopt;
    auto p = m_impl->camera.project(glm::dvec3(*c));
    if (!p) return std::nullopt;
    return p->toPoint();
}

QString SceneViewport::entityAt(QPoint position) const {
    return m_impl->scene.pick(position);
}

int SceneViewport::meshActorCount() const {
    return m_impl->scene.meshEntityCount();
}

int SceneViewport::loadedMeshCount() const {
    return m_impl->scene.loadedMeshCount();
}

int SceneViewport::propCount() const {
    return m_impl->renderer->GetViewProps()->GetNumberOfItems();
}

bool SceneViewport::isHighlighted(const QString& entity) const {
    const Entry* entry = m_impl->scene.find(entity);
    return entry && entry->selected;
}

QString SceneViewport::iconKind(const QString& entity) const {
    static const char* const kKindNames[] = {"mesh",  "marker", "light",
                                             "sound", "camera", "playerStart"};
    const Entry* entry = m_impl->scene.find(entity);
    if (!entry || entry->kind == Kind::Mesh || entry->trigger) return {};
    return QString::fromLatin1(kKindNames[int(entry->kind)]);
}

std::optional<QPoint> SceneViewport::gizmoHandlePosition(Axis axis) const {
    return m_impl->gizmo.handlePosition(axis);
}

std::optional<QPoint> SceneViewport::triggerHandlePosition(int face) const {
    return m_impl->box.handlePosition(face);
}

bool SceneViewport::boxWidgetShown() const {
    return m_impl->box.shown();
}

std::optional<QPoint> SceneViewport::waypointPosition(const QString& route, int index) const {
    const Entry* entry = m_impl->scene.find(route);
    if (!entry || index < 0 || index >= int(entry->waypoints.size())) return std::nullopt;
    auto p = m_impl->camera.project(waypointHandle(entry->waypoints[std::size_t(index)]));
    if (!p) return std::nullopt;
    return p->toPoint();
}

int SceneViewport::selectedWaypoint() const {
    return m_impl->routes.picked().index;
}

bool SceneViewport::isFlying() const {
    return m_impl->fly.flying();
}
double SceneViewport::flySpeed() const {
    return m_impl->fly.speed();
}

QVector3D SceneViewport::cameraFocalPoint() const {
    glm::dvec3 f = m_impl->camera.focalPoint();
    return QVector3D(float(f.x), float(f.y), float(f.z));
}

QVector3D SceneViewport::cameraPosition() const {
    glm::dvec3 p = m_impl->camera.eye();
    return QVector3D(float(p.x), float(p.y), float(p.z));
}

void SceneViewport::setCamera(const QVector3D& position, const QVector3D& focalPoint,
                              const QVector3D& viewUp) {
    m_impl->camera.set({position.x(), position.y(), position.z()},
                       {focalPoint.x(), focalPoint.y(), focalPoint.z()},
                       {viewUp.x(), viewUp.y(), viewUp.z()});
    m_impl->requestRender();
}

void SceneViewport::focusSelection() {
    Impl& d = *m_impl;
    auto bounds = d.scene.selectionBounds(d.document.selection());
    if (!bounds) return;
    d.camera.frame(*bounds);
    d.requestRender();
}

void SceneViewport::renderNow() {
    m_impl->renderNow();
}

void SceneViewport::resetCamera() {
    m_impl->camera.placeOverview();
    m_impl->requestRender();
}

bool SceneViewport::eventFilter(QObject* watched, QEvent* event) {
    // The view's construction (its children, its window) sends events before m_impl is set.
    if (!m_impl || watched != m_impl->widget || !m_impl->document.isOpen())
        return QWidget::eventFilter(watched, event);
    return m_impl->controller.handle(*event);
}

void SceneViewport::dragEnterEvent(QDragEnterEvent* event) {
    if (event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        event->acceptProposedAction();
}

void SceneViewport::dragMoveEvent(QDragMoveEvent* event) {
    if (event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        event->acceptProposedAction();
}

void SceneViewport::dropEvent(QDropEvent* event) {
    Impl& d = *m_impl;
    if (!d.document.isOpen() ||
        !event->mimeData()->hasFormat(QString::fromLatin1(kTemplateMimeType)))
        return;
    QString templateName =
        QString::fromUtf8(event->mimeData()->data(QString::fromLatin1(kTemplateMimeType)))
            .trimmed();
    glm::dvec3 p = d.scene.surfaceAt(d.widget->mapFrom(this, event->pos()));
    if (d.settings.snap) p = snappedToGrid(p, d.settings.steps.grid);
    QString error;
    QString name = model::placeTemplate(d.document, templateName,
                                        glm::vec3(float(roundedToMillimetre(p.x)),
                                                  float(roundedToMillimetre(p.y)),
                                                  float(roundedToMillimetre(p.z))),
                                        &error);
    if (name.isEmpty()) {
        core::log(core::LogLevel::Warning, "studio",
                  "cannot place `" + toStd(templateName) + "`: " + toStd(error));
        event->ignore();
        return;
    }
    event->acceptProposedAction();
}

} // namespace kage::studio::viewport
