// Piece counts against CGAL 5.5: PMP::clip(clip_volume(true)) once per side, then
// split_connected_components (components of positive volume; a cavity shell is not a piece).

#include "tests/cutting/CutChecks.h"
#include "tests/cutting/CutCorpus.h"

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/cutting/ReferenceClip.h"

#include <gtest/gtest.h>

using namespace kage;
using namespace kage::cutting;

TEST(ReferenceClip, PieceCountsMatchCgalClipOnTheCorpus) {
    PlaneCutter cutter;
    std::uint32_t seed = 1000;
    for (const corpus::Case& c : corpus::corpus()) {
        if (!c.closed) continue; // clip_volume needs a closed mesh
        reference::ReferenceClipper clipper(c.mesh);
        ASSERT_TRUE(clipper.valid()) << c.name;
        std::vector<CutPlane> planes = corpus::randomPlanes(c.mesh, 200, seed++);
        std::vector<CutPlane> adversarial = corpus::adversarialPlanes(c.mesh, seed++);
        planes.insert(planes.end(), adversarial.begin(), adversarial.end());
        std::size_t compared = 0, pinchedPlanes = 0;
        for (std::size_t i = 0; i < planes.size(); ++i) {
            CutResult r = cutter.cut(c.mesh, planes[i]);
            ASSERT_EQ(checks::checkCut(c.mesh, planes[i], r), "") << c.name << " plane " << i;
            if (!r.cut) continue; // a miss gives the input as one piece by definition
            // Where loops touch at a vertex on the plane (a saddle), the pieces meeting there only
            // are separate for Kage and one for CGAL's counting; compared by volume only.
            // Vertices snapped onto the plane likewise: CGAL sees them a hair off it, where a
            // sliver thinner than the tolerance can join or split pieces.
            const bool pinched = r.pinchPoints > 0 || r.snappedPoints > 0;
            reference::ClipCounts counts = clipper.pieceCounts(planes[i]);
            if (!counts.ok) continue;
            std::size_t above = 0, below = 0;
            for (const CutPiece& p : r.pieces)
                (p.side == CutSide::Above ? above : below)++;
            if (!pinched) {
                EXPECT_EQ(above, counts.above) << c.name << " plane " << i << " above";
                EXPECT_EQ(below, counts.below) << c.name << " plane " << i << " below";
            } else {
                ++pinchedPlanes;
            }
            double volume = 0;
            for (const CutPiece& p : r.pieces)
                volume += p.side == CutSide::Above ? p.volume : 0;
            EXPECT_NEAR(volume, counts.aboveVolume,
                        1e-5 * (std::abs(counts.aboveVolume) + std::abs(counts.belowVolume)))
                << c.name << " plane " << i;
            ++compared;
        }
        EXPECT_GT(compared, 150u) << c.name;
        EXPECT_LT(pinchedPlanes, 80u) << c.name;
    }
}
