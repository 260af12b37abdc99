#include "runtime/render/Image.h"

#include "runtime/io/File.h"

#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#define STBI_ONLY_TGA
#define STBI_ONLY_JPEG
#define STBI_FAILURE_USERMSG
#include <stb/stb_image.h>
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>

namespace kage::render {

std::optional<Image> loadImage(const std::string& file, core::Diagnostics& diagnostics,
                               const std::string& displayName) {
    std::string name = displayName.empty() ? file : displayName;
    std::string error;
    auto bytes = io::readTextFile(file, 256u * 1024u * 1024u, &error);
    if (!bytes) {
        diagnostics.error({name}, "cannot read image: " + error);
        return std::nullopt;
    }
    int width = 0, height = 0, channels = 0;
    stbi_uc* data = stbi_load_from_memory(reinterpret_cast<const stbi_uc*>(bytes->data()),
                                          int(bytes->size()), &width, &height, &channels, 4);
    if (!data) {
        diagnostics.error({name}, std::string("cannot decode image (PNG, TGA or JPG expected): ") +
                                      stbi_failure_reason());
        return std::nullopt;
    }
    Image image;
    image.width = width;
    image.height = height;
    image.pixels.assign(data, data + std::size_t(width) * std::size_t(height) * 4);
    stbi_image_free(data);
    return image;
}

namespace {
void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::string*>(context);
    out->append(static_cast<const char*>(data), std::size_t(size));
}
} // namespace

bool savePng(const Image& image, const std::string& file, std::string* error) {
    if (image.empty()) {
        if (error) *error = "empty image";
        return false;
    }
    std::string bytes;
    if (!stbi_write_png_to_func(appendBytes, &bytes, image.width, image.height, 4,
                                image.pixels.data(), image.width * 4)) {
        if (error) *error = "PNG encoding failed";
        return false;
    }
    return io::writeFileAtomically(file, bytes, error);
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold) {
    ImageDifference result;
    if (a.width != b.width || a.height != b.height || a.pixels.size() != b.pixels.size())
        return result;
    result.sizeMatches = true;
    std::size_t over = 0;
    double sum = 0;
    for (std::size_t p = 0; p < a.pixels.size(); p += 4) {
        int worst = 0;
        for (int c = 0; c < 4; ++c) {
            int d = std::abs(int(a.pixels[p + c]) - int(b.pixels[p + c]));
            worst = std::max(worst, d);
            sum += d;
        }
        result.maxChannelDifference = std::max(result.maxChannelDifference, worst);
        if (worst > threshold) ++over;
    }
    std::size_t count = a.pixels.size() / 4;
    result.meanChannelDifference = count ? sum / double(a.pixels.size()) : 0;
    result.fractionOverThreshold = count ? double(over) / double(count) : 0;
    return result;
}

} // namespace kage::render
