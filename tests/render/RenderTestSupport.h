#pragma once

// Shared by the render tests: the package file system of this tree, a surfaceless GL
// context, the small fixed scenes each shader is checked on, and baseline comparison.
//
// Baselines live in tests/render/baselines/NAME.png. To refresh them after an intended
// change, run the tests with KAGE_UPDATE_BASELINES=1 and look at the new PNGs before
// committing them:  KAGE_UPDATE_BASELINES=1 build/default/bin/render_test

#include "runtime/geometry/Primitives.h"
#include "runtime/io/PackageFileSystem.h"
#include "runtime/render/Renderer.h"
#include "tests/render/EglContext.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>

namespace kage::render::test {

inline io::PackageFileSystem treePackages() {
    io::PackageFileSystem files;
    files.addRoot(std::string(KAGE_SOURCE_DIR) + "/packages");
    return files;
}

/** Compares with tests/render/baselines/NAME.png (channel tolerance 8, at most 0.5% of pixels off).
 */
inline void expectMatchesBaseline(const Image& image, const std::string& name) {
    std::string baseline =
        std::string(KAGE_SOURCE_DIR) + "/tests/render/baselines/" + name + ".png";
    std::string actual = std::string(KAGE_BINARY_DIR) + "/render-actual-" + name + ".png";
    savePng(image, actual);
    const char* update = std::getenv("KAGE_UPDATE_BASELINES");
    if (update && std::string(update) == "1") {
        std::string error;
        ASSERT_TRUE(savePng(image, baseline, &error)) << error;
        return;
    }
    core::Diagnostics d;
    auto expected = loadImage(baseline, d);
    ASSERT_TRUE(expected) << d.toString() << " (refresh with KAGE_UPDATE_BASELINES=1)";
    ImageDifference diff = compareImages(image, *expected, 8);
    ASSERT_TRUE(diff.sizeMatches) << name << ": size differs from the baseline";
    EXPECT_LE(diff.fractionOverThreshold, 0.005)
        << name << ": " << diff.fractionOverThreshold * 100 << "% of pixels differ (max "
        << diff.maxChannelDifference << "); actual image: " << actual;
}

/** The fixed lit scene: a stone floor, a torus and a box, red and blue point lights, moonlight. */
struct LitScene {
    MeshId floor = -1, torus = -1, box = -1;

    void upload(Renderer& r) {
        floor = r.uploadMesh(geometry::makeBox({12, 0.2f, 12}));
        torus = r.uploadMesh(geometry::makeTorus(1.2f, 0.4f, 48, 24));
        box = r.uploadMesh(geometry::makeBox({1.5f, 1.5f, 1.5f}));
    }
    void submit(Renderer& r) const {
        glm::mat4 floorModel = glm::translate(glm::mat4(1), glm::vec3(0, -0.1f, 0));
        r.submit(DrawItem{floor, "Base/materials/Stone.kmaterial", floorModel});
        r.submit(DrawItem{torus, "", glm::translate(glm::mat4(1), glm::vec3(-1.5f, 0.4f, 0))});
        r.submit(DrawItem{box, "", glm::translate(glm::mat4(1), glm::vec3(2, 0.75f, -1))});
        Light red;
        red.position = {-3, 1.5f, 2};
        red.colour = {1, 0.3f, 0.2f};
        red.intensity = 2;
        red.range = 7;
        r.submit(red);
        Light blue;
        blue.position = {3, 2, 2};
        blue.colour = {0.3f, 0.5f, 1};
        blue.intensity = 2;
        blue.range = 8;
        r.submit(blue);
        Light moon;
        moon.type = LightType::Directional;
        moon.direction = {-0.3f, -1, -0.4f};
        moon.colour = {0.25f, 0.28f, 0.4f};
        r.submit(moon);
    }
    static Camera camera() { return Camera::lookAt({0, 7, 9}, {0, 0, 0}); }
};

/** `count` wavefront sources at seeded random positions over a square of side `size`. */
inline std::vector<SoundWaveSource> randomSources(int count, float size, double spread,
                                                  unsigned seed) {
    std::mt19937 random(seed);
    std::uniform_real_distribution<float> coordinate(-size / 2, size / 2);
    std::uniform_real_distribution<double> start(0, spread);
    std::vector<SoundWaveSource> sources;
    for (int i = 0; i < count; ++i) {
        SoundWaveSource s;
        s.position = {coordinate(random), 0.05f, coordinate(random)};
        s.startTime = start(random);
        sources.push_back(s);
    }
    return sources;
}

} // namespace kage::render::test

namespace kage::render::test {

/** One surfaceless context for the whole test process, resized per test. */
inline EglContext& sharedContext(int width, int height) {
    static EglContext context(width, height);
    if (context.ok()) context.resize(width, height);
    return context;
}

} // namespace kage::render::test
