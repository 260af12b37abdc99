// PlaneCutter on one mesh made of many disjoint closed components (a 20 x 20 grid of small tori,
// about 100k triangles): the pieces are the crossed components split in two plus the untouched
// ones, each closed, volumes adding up; and the memory a cut allocates stays linear in the input
// (a side's triangle bound per piece was quadratic: 1.5 GB and 17 s for the plane through all 400).
//
// Its own executable: it replaces the global operator new/delete to track the peak of the bytes
// live during one cut.

#include "tests/cutting/CutChecks.h"

#include "runtime/cutting/PlaneCutter.h"
#include "runtime/geometry/Primitives.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <new>

namespace {

// Live bytes and their peak, for every allocation through the global operator new.
std::atomic<std::size_t> liveBytes{0};
std::atomic<std::size_t> peakBytes{0};
constexpr std::size_t kHeader = alignof(std::max_align_t);

void* allocate(std::size_t size) {
    void* block = std::malloc(size + kHeader);
    if (!block) throw std::bad_alloc();
    *static_cast<std::size_t*>(block) = size;
    std::size_t now = liveBytes.fetch_add(size) + size;
    std::size_t peak = peakBytes.load();
    while (now > peak && !peakBytes.compare_exchange_weak(peak, now)) {
    }
    return static_cast<char*>(block) + kHeader;
}

void release(void* p) noexcept {
    if (!p) return;
    void* block = static_cast<char*>(p) - kHeader;
    liveBytes.fetch_sub(*static_cast<std::size_t*>(block));
    std::free(block);
}

} // namespace

void* operator new(std::size_t size) {
    return allocate(size);
}
void* operator new[](std::size_t size) {
    return allocate(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size);
    } catch (...) {
        return nullptr;
    }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
    try {
        return allocate(size);
    } catch (...) {
        return nullptr;
    }
}
void operator delete(void* p) noexcept {
    release(p);
}
void operator delete[](void* p) noexcept {
    release(p);
}
void operator delete(void* p, std::size_t) noexcept {
    release(p);
}
void operator delete[](void* p, std::size_t) noexcept {
    release(p);
}
void operator delete(void* p, const std::nothrow_t&) noexcept {
    release(p);
}
void operator delete[](void* p, const std::nothrow_t&) noexcept {
    release(p);
}

using namespace kage;
using namespace kage::cutting;

namespace {

constexpr int kGrid = 20; // tori per row and column, one unit apart in x and z

/** 400 tori (ring radius 0.3 around y, tube 0.1, 256 triangles each) in one mesh. */
geometry::Mesh toriGrid() {
    const geometry::Mesh torus = geometry::makeTorus(0.3f, 0.1f, 16, 8);
    geometry::Mesh grid;
    for (int i = 0; i < kGrid; ++i)
        for (int j = 0; j < kGrid; ++j) {
            geometry::Mesh t = torus;
            for (glm::vec3& p : t.positions)
                p += glm::vec3(float(i), 0.0f, float(j));
            grid.append(t);
        }
    return grid;
}

std::size_t meshBytes(const geometry::Mesh& m) {
    auto bytes = [](const auto& v) { return v.size() * sizeof(v[0]); };
    return bytes(m.positions) + bytes(m.normals) + bytes(m.tangents) + bytes(m.uv0) + bytes(m.uv1) +
           bytes(m.colors) + bytes(m.skinWeights) + bytes(m.skinJoints) + bytes(m.indices) +
           bytes(m.triangleSubmesh);
}

} // namespace

TEST(PlaneCutterManyComponents, PiecesPerComponentClosedAndMemoryLinear) {
    const geometry::Mesh grid = toriGrid();
    const std::size_t perTorus = grid.positions.size() / (kGrid * kGrid);
    ASSERT_EQ(grid.positions.size(), perTorus * kGrid * kGrid);
    ASSERT_GE(grid.triangleCount(), 100000u);
    const std::size_t inputBytes = meshBytes(grid);

    const CutPlane planes[] = {
        {{5.07, 0.0, 0.0}, {1.0, 0.0, 0.0}},      // one column, through both arms of each ring
        {{0.0, 0.0, 12.23}, {0.0, 0.0, 1.0}},     // one row, through one arm of each ring
        {{10.05, 0.0, 9.0}, {1.0, 0.0, 1.0}},     // the diagonal i + j = 19
        {{0.0, 0.013, 0.0}, {0.002, 1.0, 0.003}}, // every torus, near its equator
        {{3.2, 0.0, 7.45}, {0.3, 0.0, -1.0}},     // a slanted line across the grid
    };
    PlaneCutter cutter;
    for (const CutPlane& plane : planes) {
        // Components crossed: vertices on both sides of the plane.
        const glm::dvec3 n = glm::normalize(plane.normal);
        std::size_t crossed = 0, untouchedAbove = 0;
        for (std::size_t k = 0; k < std::size_t(kGrid * kGrid); ++k) {
            double lo = 1e30, hi = -1e30;
            for (std::size_t v = k * perTorus; v < (k + 1) * perTorus; ++v) {
                double d = glm::dot(glm::dvec3(grid.positions[v]) - plane.point, n);
                lo = std::min(lo, d);
                hi = std::max(hi, d);
            }
            if (lo < 0 && hi > 0)
                ++crossed;
            else
                untouchedAbove += lo > 0;
        }
        ASSERT_GT(crossed, 0u);
        const std::size_t untouched = kGrid * kGrid - crossed;

        ASSERT_TRUE(cutter.cut(grid, plane).ok); // warm the cutter's scratch for this plane
        const std::size_t before = liveBytes.load();
        peakBytes.store(before);
        CutResult result = cutter.cut(grid, plane);
        const std::size_t peak = peakBytes.load() - before;

        ASSERT_TRUE(result.ok) << result.error;
        ASSERT_TRUE(result.cut);
        EXPECT_EQ(result.pieces.size(), 2 * crossed + untouched);
        std::size_t above = 0, pieceBytes = 0, indexCapacity = 0, pieceIndices = 0;
        for (const CutPiece& p : result.pieces) {
            above += p.side == CutSide::Above;
            EXPECT_TRUE(p.closed);
            pieceBytes += meshBytes(p.mesh);
            indexCapacity += p.mesh.indices.capacity();
            pieceIndices += p.mesh.indices.size();
        }
        EXPECT_EQ(above, crossed + untouchedAbove);
        EXPECT_EQ(checks::checkCut(grid, plane, result), ""); // closed, oriented, volumes add up
        // The pieces keep no more index storage than they use (plus a little per piece).
        EXPECT_LE(indexCapacity, pieceIndices + pieceIndices / 4 + 3 * 64 * result.pieces.size());
        EXPECT_LE(indexCapacity, 2 * pieceIndices);
        // Everything the cut had allocated at once: the pieces and per-cut buffers, linear in
        // the input (measured: 1.3x the pieces' bytes, or 3.9x the input for the plane through
        // every torus; a side's bound per piece made that 400x).
        EXPECT_LE(peak, 2 * pieceBytes + inputBytes)
            << "pieces " << pieceBytes << " B, input " << inputBytes << " B";
    }
}
