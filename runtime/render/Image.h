#pragma once

#include "runtime/core/Error.h"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace kage::render {

/**
 * An 8-bit RGBA picture in memory, rows top to bottom. What textures are loaded into, what the
 * renderer's read-back returns, and what render tests compare against their baselines.
 */
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; // width * height * 4, row-major from the top row

    bool empty() const { return width <= 0 || height <= 0; }
    std::uint8_t* at(int x, int y) {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
    const std::uint8_t* at(int x, int y) const {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
};

/** Reads PNG, TGA or JPG (through stb_image) as RGBA8. Problems go to `diagnostics`, located at
 * `displayName`. */
std::optional<Image> loadImage(const std::string& file, core::Diagnostics& diagnostics,
                               const std::string& displayName = {});
/** Writes a PNG atomically; false with `error` when it cannot. */
bool savePng(const Image& image, const std::string& file, std::string* error = nullptr);

/** How far two images of the same size are apart. */
struct ImageDifference {
    bool sizeMatches = false;
    int maxChannelDifference = 0; // 0..255
    double meanChannelDifference = 0;
    double fractionOverThreshold =
        0; // pixels whose largest channel difference exceeds the threshold
};

/** Compares per channel; a pixel counts as different when some channel differs by more than
 * `threshold`. */
ImageDifference compareImages(const Image& a, const Image& b, int threshold);

} // namespace kage::render
