#include "editor/viewport/SceneOverlays.h"

#include "editor/viewport/ViewportColours.h"

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkConeSource.h>
#include <vtkFloatArray.h>
#include <vtkGlyph3D.h>
#include <vtkNew.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTransformPolyDataFilter.h>
#include <vtkUnsignedCharArray.h>

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <vector>

namespace kage::studio::viewport {

namespace {

const unsigned char kIconColours[kIconKinds][3] = {
    {225, 225, 240}, {255, 220, 90}, {90, 210, 230}, {170, 190, 255}, {110, 230, 120}};
const unsigned char kLink[3] = {230, 90, 230}, kSight[3] = {250, 230, 120},
                    kHearing[3] = {110, 170, 255}, kRoute[3] = {80, 200, 255},
                    kSelectedRoute[3] = {255, 170, 60};

/**
 * Translucent cone fills overlap heavily in crowded levels (the software rasteriser pays for
 * every layer): past this many guards only the selected ones are filled, all are outlined.
 */
constexpr int kFilledCones = 64;

const unsigned char* triggerColour(const QString& filter) {
    static const unsigned char player[3] = {90, 220, 120}, guards[3] = {235, 85, 80},
                               any[3] = {235, 210, 80}, tag[3] = {180, 120, 240};
    if (filter == "guards") return guards;
    if (filter == "any") return any;
    if (filter == "tag") return tag;
    return player;
}

/** Growing polydata: points, lines, polygons and a colour per cell. */
struct Batch {
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    vtkSmartPointer<vtkCellArray> lines = vtkSmartPointer<vtkCellArray>::New();
    vtkSmartPointer<vtkCellArray> polys = vtkSmartPointer<vtkCellArray>::New();
    std::vector<std::array<unsigned char, 3>> lineColours, polyColours;

    vtkIdType point(glm::vec3 p) { return points->InsertNextPoint(p.x, p.y, p.z); }
    void line(glm::vec3 a, glm::vec3 b, const unsigned char* c) {
        vtkIdType ids[2] = {point(a), point(b)};
        lines->InsertNextCell(2, ids);
        lineColours.push_back({c[0], c[1], c[2]});
    }
    void polyline(const std::vector<glm::vec3>& ps, const unsigned char* c) {
        if (ps.size() < 2) return;
        std::vector<vtkIdType> ids;
        for (glm::vec3 p : ps)
            ids.push_back(point(p));
        lines->InsertNextCell(vtkIdType(ids.size()), ids.data());
        lineColours.push_back({c[0], c[1], c[2]});
    }
    void polygon(const std::vector<glm::vec3>& ps, const unsigned char* c) {
        std::vector<vtkIdType> ids;
        for (glm::vec3 p : ps)
            ids.push_back(point(p));
        polys->InsertNextCell(vtkIdType(ids.size()), ids.data());
        polyColours.push_back({c[0], c[1], c[2]});
    }
    /** An arrowhead at `tip` pointing along `direction` (in the ground plane). */
    void arrowhead(glm::vec3 tip, glm::vec3 direction, float size, const unsigned char* c) {
        direction.y = 0;
        if (glm::length(direction) < 1e-5f) return;
        direction = glm::normalize(direction);
        glm::vec3 side(-direction.z, 0, direction.x);
        line(tip, tip - direction * size + side * size * 0.6f, c);
        line(tip, tip - direction * size - side * size * 0.6f, c);
    }
    vtkSmartPointer<vtkPolyData> finish() {
        auto data = vtkSmartPointer<vtkPolyData>::New();
        data->SetPoints(points);
        data->SetLines(lines);
        data->SetPolys(polys);
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetNumberOfComponents(3);
        colours->SetName("colours");
        // VTK orders cells verts, lines, polys, strips.
        for (auto& c : lineColours)
            colours->InsertNextTypedTuple(c.data());
        for (auto& c : polyColours)
            colours->InsertNextTypedTuple(c.data());
        data->GetCellData()->SetScalars(colours);
        return data;
    }
};

/** Points with a colour each (and a direction, for oriented glyphs). */
struct GlyphPoints {
    vtkSmartPointer<vtkPoints> points = vtkSmartPointer<vtkPoints>::New();
    vtkSmartPointer<vtkUnsignedCharArray> colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    vtkSmartPointer<vtkFloatArray> directions = vtkSmartPointer<vtkFloatArray>::New();
    GlyphPoints() {
        colours->SetNumberOfComponents(3);
        colours->SetName("colours");
        directions->SetNumberOfComponents(3);
        directions->SetName("directions");
    }
    /** The glyphs of `source` at the points, coloured per point, oriented or not. */
    vtkPolyData* glyphs(vtkPolyData* source, bool oriented, bool withDirections) {
        vtkNew<vtkPolyData> input;
        input->SetPoints(points);
        input->GetPointData()->SetScalars(colours);
        if (withDirections) input->GetPointData()->SetVectors(directions);
        m_glyphs->SetInputData(input);
        m_glyphs->SetSourceData(source);
        m_glyphs->SetColorModeToColorByScalar();
        m_glyphs->SetScaleModeToDataScalingOff();
        if (withDirections) {
            m_glyphs->SetOrient(oriented);
            m_glyphs->SetVectorModeToUseVector();
        } else {
            m_glyphs->OrientOff();
        }
        m_glyphs->Update();
        return m_glyphs->GetOutput();
    }

private:
    vtkNew<vtkGlyph3D> m_glyphs;
};

vtkSmartPointer<vtkActor> batchActor(vtkRenderer& renderer) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetScalarModeToUseCellData();
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff();
    actor->GetProperty()->LightingOff();
    renderer.AddActor(actor);
    return actor;
}

vtkSmartPointer<vtkActor> pointColouredActor(vtkRenderer& renderer) {
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetScalarModeToUsePointData();
    mapper->SetColorModeToDirectScalars();
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->PickableOff();
    renderer.AddActor(actor);
    return actor;
}

void setBatch(vtkActor* actor, Batch& batch) {
    static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(batch.finish());
}

void setGlyphs(vtkActor* actor, vtkPolyData* glyphs) {
    static_cast<vtkPolyDataMapper*>(actor->GetMapper())->SetInputData(glyphs);
}

/** Everything one sync() draws, entity by entity. */
struct OverlayBuild {
    OverlayBuild(const Entries& entries, const WaypointPick& picked, bool perception)
        : entries(entries), picked(picked), perception(perception) {}

    const Entries& entries;
    const WaypointPick& picked;
    const bool perception;
    int guards = 0;
    std::array<GlyphPoints, kIconKinds> icons;
    GlyphPoints handles;
    Batch triggers, routes, fill, rings;

    void icon(const Entry& entry) {
        int k = int(entry.kind) - int(Kind::Marker);
        GlyphPoints& glyph = icons[std::size_t(k)];
        glm::vec3 c = iconCentre(entry);
        glyph.points->InsertNextPoint(c.x, c.y, c.z);
        glyph.colours->InsertNextTypedTuple(entry.selected ? kSelected : kIconColours[k]);
        glm::vec3 forward = facing(entry.pose);
        glyph.directions->InsertNextTuple3(forward.x, forward.y, forward.z);
    }

    void triggerBox(const Entry& entry) {
        auto corner = boxCorners(entry.pose.position, entry.pose.rotation, entry.extents);
        const unsigned char* c = entry.selected ? kSelected : triggerColour(entry.filter);
        static const int faces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                        {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
        for (const auto& f : faces)
            triggers.polygon({corner[std::size_t(f[0])], corner[std::size_t(f[1])],
                              corner[std::size_t(f[2])], corner[std::size_t(f[3])]},
                             c);
    }

    /** A post at the first waypoint with an arrow the way the guard faces there. */
    void staticPost(const Entry& entry, glm::vec3 base, const unsigned char* c) {
        routes.line(base, base + glm::vec3(0, 1.6f, 0), c);
        glm::vec3 look = entry.waypoints.front().facing;
        if (glm::length(look) < 1e-5f) look = facing(entry.pose);
        look.y = 0;
        if (glm::length(look) > 1e-5f) {
            glm::vec3 tip = base + glm::vec3(0, 0.8f, 0) + glm::normalize(look) * 1.5f;
            routes.line(base + glm::vec3(0, 0.8f, 0), tip, c);
            routes.arrowhead(tip, look, 0.4f, c);
        }
    }

    void route(const QString& name, const Entry& entry) {
        const unsigned char* c = entry.selected ? kSelectedRoute : kRoute;
        std::vector<glm::vec3> line;
        for (const ai::Waypoint& w : entry.waypoints)
            line.push_back(waypointHandle(w));
        for (std::size_t i = 0; i < line.size(); ++i) {
            handles.points->InsertNextPoint(line[i].x, line[i].y, line[i].z);
            bool isPicked = name == picked.route && int(i) == picked.index;
            handles.colours->InsertNextTypedTuple(isPicked ? kSelected : c);
        }
        if (entry.routeType == ai::RouteType::Static) {
            staticPost(entry, line.front(), c);
            return;
        }
        bool loop = entry.routeType == ai::RouteType::Circular && line.size() > 2;
        std::vector<glm::vec3> drawn = line;
        if (loop) drawn.push_back(line.front());
        routes.polyline(drawn, c);
        for (std::size_t i = 0; i + 1 < drawn.size(); ++i) {
            glm::vec3 a = drawn[i], b = drawn[i + 1], d = b - a;
            if (loop) { // one way round
                routes.arrowhead(a + d * 0.55f, d, 0.35f, c);
            } else { // there and back: arrows both ways
                routes.arrowhead(a + d * 0.62f, d, 0.35f, c);
                routes.arrowhead(a + d * 0.38f, -d, 0.35f, c);
            }
        }
    }

    /** A magenta line from the guard to the first waypoint of each route it walks. */
    void routeLinks(const Entry& entry) {
        for (const QString& route : entry.routes) {
            auto r = entries.find(route);
            if (r == entries.end() || r->second.routeComponent.isEmpty() ||
                r->second.waypoints.empty())
                continue;
            routes.line(entry.pose.position + glm::vec3(0, 1.0f, 0),
                        waypointHandle(r->second.waypoints.front()), kLink);
        }
    }

    /** The sight cone (filled and outlined) and the hearing circle, just over the grid. */
    void perceptionOf(const Entry& entry) {
        glm::vec3 at = entry.pose.position + glm::vec3(0, 0.14f, 0);
        glm::vec3 forward = facing(entry.pose);
        forward.y = 0;
        if (glm::length(forward) < 1e-5f) forward = glm::vec3(0, 0, -1);
        forward = glm::normalize(forward);
        float yaw = std::atan2(forward.x, -forward.z), half = glm::radians(entry.halfAngle);
        const int steps = 24;
        std::vector<glm::vec3> fan{at}, arc;
        for (int i = 0; i <= steps; ++i) {
            float a = yaw - half + 2 * half * float(i) / steps;
            glm::vec3 p = at + entry.sightRadius * glm::vec3(std::sin(a), 0, -std::cos(a));
            fan.push_back(p);
            arc.push_back(p);
        }
        if (entry.sightRadius > 0 && half > 0) {
            if (guards <= kFilledCones || entry.selected)
                for (int i = 0; i < steps; ++i)
                    fill.polygon({at, fan[std::size_t(i) + 2], fan[std::size_t(i) + 1]}, kSight);
            std::vector<glm::vec3> outline{at};
            outline.insert(outline.end(), arc.begin(), arc.end());
            outline.push_back(at);
            rings.polyline(outline, kSight);
        }
        if (entry.hearing > 0) {
            std::vector<glm::vec3> circle;
            for (int i = 0; i <= 48; ++i) {
                float a = 2 * float(M_PI) * float(i) / 48;
                circle.push_back(at + entry.hearing * glm::vec3(std::cos(a), 0, std::sin(a)));
            }
            rings.polyline(circle, kHearing);
        }
    }

    void add(const QString& name, const Entry& entry) {
        if (entry.kind != Kind::Mesh && !entry.trigger && entry.visible) icon(entry);
        if (entry.trigger) triggerBox(entry);
        if (!entry.routeComponent.isEmpty() && !entry.waypoints.empty()) route(name, entry);
        if (entry.guard) {
            routeLinks(entry);
            if (perception) perceptionOf(entry);
        }
    }
};

} // namespace

SceneOverlays::SceneOverlays(vtkRenderer& renderer) {
    makeIconShapes();
    makeActors(renderer);
    makeGrid(renderer);
    makeLegend(renderer);
}

SceneOverlays::~SceneOverlays() = default;

void SceneOverlays::makeIconShapes() {
    // About half a metre each, and the waypoint handle.
    vtkNew<vtkSphereSource> marker;
    marker->SetRadius(0.25);
    marker->Update();
    vtkNew<vtkSphereSource> light; // a diamond
    light->SetRadius(0.3);
    light->SetThetaResolution(4);
    light->SetPhiResolution(3);
    light->Update();
    vtkNew<vtkConeSource> sound; // a loudspeaker's cone, opening the way it faces
    sound->SetHeight(0.45);
    sound->SetRadius(0.22);
    sound->SetDirection(-1, 0, 0);
    sound->SetResolution(12);
    sound->Update();
    vtkNew<vtkConeSource> camera; // a viewing pyramid, apex at the eye
    camera->SetHeight(0.5);
    camera->SetRadius(0.3);
    camera->SetDirection(-1, 0, 0);
    camera->SetResolution(4);
    camera->Update();
    vtkNew<vtkArrowSource> start; // an arrow the way the player will face
    start->SetTipRadius(0.15);
    start->SetShaftRadius(0.06);
    start->Update();
    vtkNew<vtkTransform> arrowPlace;
    arrowPlace->Translate(-0.4, 0, 0);
    arrowPlace->Scale(0.8, 0.8, 0.8);
    vtkNew<vtkTransformPolyDataFilter> arrow;
    arrow->SetTransform(arrowPlace);
    arrow->SetInputData(start->GetOutput());
    arrow->Update();
    m_iconSources = {marker->GetOutput(), light->GetOutput(), sound->GetOutput(),
                     camera->GetOutput(), arrow->GetOutput()};
    vtkNew<vtkSphereSource> handle;
    handle->SetRadius(0.18);
    handle->Update();
    m_handleSource = handle->GetOutput();
}

void SceneOverlays::makeActors(vtkRenderer& renderer) {
    for (auto& actor : m_iconActors)
        actor = pointColouredActor(renderer);
    m_triggerFaces = batchActor(renderer);
    m_triggerFaces->GetProperty()->SetOpacity(0.22);
    m_triggerFaces->GetProperty()->BackfaceCullingOff();
    m_triggerEdges = vtkSmartPointer<vtkActor>::New();
    m_triggerEdges->SetMapper(m_triggerFaces->GetMapper());
    m_triggerEdges->GetProperty()->SetRepresentationToWireframe();
    m_triggerEdges->GetProperty()->LightingOff();
    m_triggerEdges->PickableOff();
    renderer.AddActor(m_triggerEdges);
    m_routeLines = batchActor(renderer);
    m_routeLines->GetProperty()->SetLineWidth(2);
    m_waypointHandles = pointColouredActor(renderer);
    m_perceptionFill = batchActor(renderer);
    m_perceptionFill->GetProperty()->SetOpacity(0.16);
    m_perceptionLines = batchActor(renderer);
}

void SceneOverlays::makeGrid(vtkRenderer& renderer) {
    // A 1 m grid over 40 x 40 m, just above y = 0 so it is not hidden in a ground slab's top.
    vtkNew<vtkPlaneSource> plane;
    plane->SetOrigin(-20, 0.12, -20);
    plane->SetPoint1(20, 0.12, -20);
    plane->SetPoint2(-20, 0.12, 20);
    plane->SetResolution(40, 40);
    vtkNew<vtkPolyDataMapper> gridMapper;
    gridMapper->SetInputConnection(plane->GetOutputPort());
    m_grid = vtkSmartPointer<vtkActor>::New();
    m_grid->SetMapper(gridMapper);
    m_grid->GetProperty()->SetRepresentationToWireframe();
    m_grid->GetProperty()->SetColor(0.45, 0.5, 0.55);
    m_grid->GetProperty()->SetOpacity(0.5);
    m_grid->GetProperty()->LightingOff();
    m_grid->PickableOff();
    renderer.AddActor(m_grid);
}

void SceneOverlays::makeLegend(vtkRenderer& renderer) {
    // The LOD legend, bottom left.
    for (std::size_t i = 0; i < m_legend.size(); ++i) {
        m_legend[i] = vtkSmartPointer<vtkTextActor>::New();
        vtkTextProperty* p = m_legend[i]->GetTextProperty();
        p->SetFontSize(14);
        p->SetBold(i == 0);
        if (i == 0)
            p->SetColor(0.95, 0.95, 0.95);
        else
            p->SetColor(const_cast<double*>(kLodColours[i - 1]));
        m_legend[i]->SetDisplayPosition(10, 10 + int(m_legend.size() - 1 - i) * 18);
        m_legend[i]->VisibilityOff();
        renderer.AddActor2D(m_legend[i]);
    }
}

void SceneOverlays::setLodPreview(std::optional<double> distance) {
    m_lodDistance = distance;
    for (auto& text : m_legend)
        text->SetVisibility(bool(m_lodDistance));
    if (!m_lodDistance) return;
    m_legend[0]->SetInput(QStringLiteral("LOD at %1 m").arg(*m_lodDistance).toUtf8().constData());
    static const char* const levels[] = {"0  full mesh", "1", "2", "3"};
    for (std::size_t i = 0; i < 4; ++i)
        m_legend[i + 1]->SetInput(levels[i]);
}

void SceneOverlays::sync(const Entries& entries, const WaypointPick& picked) {
    OverlayBuild build(entries, picked, m_perception);
    for (const auto& [name, entry] : entries)
        build.guards += entry.guard ? 1 : 0;
    for (const auto& [name, entry] : entries)
        build.add(name, entry);
    for (int k = 0; k < kIconKinds; ++k) {
        // Cameras, player starts and sounds turn the way they face.
        bool oriented = k == int(Kind::Camera) - 1 || k == int(Kind::PlayerStart) - 1 ||
                        k == int(Kind::Sound) - 1;
        setGlyphs(m_iconActors[std::size_t(k)], build.icons[std::size_t(k)].glyphs(
                                                    m_iconSources[std::size_t(k)], oriented, true));
    }
    setBatch(m_triggerFaces, build.triggers);
    m_triggerEdges->SetMapper(m_triggerFaces->GetMapper());
    setBatch(m_routeLines, build.routes);
    setBatch(m_perceptionFill, build.fill);
    setBatch(m_perceptionLines, build.rings);
    m_perceptionFill->SetVisibility(m_perception);
    m_perceptionLines->SetVisibility(m_perception);
    setGlyphs(m_waypointHandles, build.handles.glyphs(m_handleSource, false, false));
}

} // namespace kage::studio::viewport
