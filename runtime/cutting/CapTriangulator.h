#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace kage::cutting {

/**
 * Triangulates the cut surface: a set of closed loops in the plane's 2D frame, given as points
 * and segments between them, possibly nested (a tube's cross-section is an outer loop with a
 * hole, three nested tubes give six loops). A constrained Delaunay triangulation (CGAL,
 * exact predicates) of all segments is built, faces are labelled with their nesting level (the
 * number of segments crossed to reach them from outside), and the faces at odd levels are the
 * cap. Each connected set of cap faces is one *region* (one annulus, one disc).
 *
 * No point is added: when segments cross (a self-intersecting input) or two points coincide,
 * the result says so (`ok == false`, with the place in `problemPoint`) and the caller must not
 * use it for a closed piece.
 *
 * The fill rule says which faces are the cap. EvenOdd: the odd nesting levels (segments'
 * directions ignored). NonZero: the faces whose winding number is not zero, the winding number
 * counting each directed segment +1 on its left (a counter-clockwise loop winds +1 around its
 * inside). For directed loops that bound a solid's section (counter-clockwise outer loops,
 * clockwise holes) the two agree; they differ where loops facing the same way are nested (two
 * outward shells one inside the other: winding 2 inside the inner loop, even level 2). With
 * either rule the winding number of every face is computed: `segmentWinding` gives each
 * segment's on its left side (where some face winds other than 0 or 1), `minWinding` and
 * `maxWinding` the range, and a segment set whose winding numbers disagree (loops that are not
 * closed directed cycles) gives `ok == false`.
 *
 * \code
 * CapTriangulator triangulator;
 * CapTriangulator::Result cap;
 * triangulator.triangulate(points2d, segments, cap);   // segments: index pairs into points2d
 * for (glm::uvec3 t : cap.triangles) emit(t);           // counter-clockwise in 2D
 * \endcode
 */
class CapTriangulator {
public:
    enum class FillRule : std::uint8_t { EvenOdd, NonZero };

    struct Result {
        std::vector<glm::uvec3> triangles;          // indices into the points, counter-clockwise
        std::vector<std::uint32_t> triangleRegion;  // region of each triangle, 0..regionCount-1
        std::vector<std::uint8_t> constrainedSides; // bit k: side from corner k to k+1 is a segment
        std::uint32_t regionCount = 0;
        /** Per input segment: the winding number on its left (0 for a skipped segment), when
         *  some face winds other than 0 or 1 (all 0 otherwise). */
        std::vector<int> segmentWinding;
        int minWinding = 0, maxWinding = 0;
        bool ok = true;
        std::string problem;
        /** Where the problem is (a crossing, a coincident point), when it has a place. */
        bool hasProblemPoint = false;
        glm::dvec2 problemPoint{0.0};
    };

    CapTriangulator();
    ~CapTriangulator();
    CapTriangulator(CapTriangulator&&) noexcept;
    CapTriangulator& operator=(CapTriangulator&&) noexcept;

    void triangulate(std::span<const glm::dvec2> points, std::span<const glm::uvec2> segments,
                     Result& result, FillRule rule = FillRule::EvenOdd);

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace kage::cutting
