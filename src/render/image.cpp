#include "swept/render/image.h"

#include <algorithm>
#include <cstdlib>

#include "swept/io/atomic_file.h"
#include "swept/math/saturating.h"

#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wconversion"
#pragma GCC diagnostic ignored "-Wsign-conversion"
#pragma GCC diagnostic ignored "-Wshadow"
#pragma GCC diagnostic ignored "-Wmissing-field-initializers"
#pragma GCC diagnostic ignored "-Wunused-parameter"
#pragma GCC diagnostic ignored "-Wunused-function"
#pragma GCC diagnostic ignored "-Wdouble-promotion"
#pragma GCC diagnostic ignored "-Wpedantic"
#endif
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb_image_write.h>
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_STATIC
#define STBI_ONLY_PNG
#include <stb_image.h>
#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

namespace swept {

namespace {

void appendBytes(void* context, void* data, int size) {
    auto* out = static_cast<std::vector<std::uint8_t>*>(context);
    const auto* bytes = static_cast<const std::uint8_t*>(data);
    out->insert(out->end(), bytes, bytes + size);
}

}  // namespace

std::uint64_t pngEncodeBytes(int width, int height) noexcept {
    // stb_image_write: the filtered rows (a filter byte and 4 bytes a
    // pixel), the deflate stream (at most about the rows' size), the PNG
    // around it, and the copy of it in encodePng's vector.
    const double rows = (4.0 * double(width) + 1.0) * double(height);
    return saturatingCount(4.0 * rows);
}

std::vector<std::uint8_t> encodePng(const Image& image) {
    std::vector<std::uint8_t> out;
    if (image.empty() || image.rgba.size() != 4 * std::size_t(image.width) * std::size_t(image.height)) return out;
    if (stbi_write_png_to_func(appendBytes, &out, image.width, image.height, 4, image.rgba.data(), 4 * image.width) ==
        0)
        out.clear();
    return out;
}

bool writePng(const std::string& path, const Image& image, std::string& error) {
    const std::vector<std::uint8_t> png = encodePng(image);
    if (png.empty()) {
        error = "cannot encode an empty image as PNG";
        return false;
    }
    AtomicFile file(path);
    if (!file.ok()) {
        error = file.error();
        return false;
    }
    file.stream().write(reinterpret_cast<const char*>(png.data()), std::streamsize(png.size()));
    if (!file.commit()) {
        error = file.error();
        return false;
    }
    return true;
}

Image readPng(const std::string& path, std::string& error) {
    Image image;
    int channels = 0;
    unsigned char* data = stbi_load(path.c_str(), &image.width, &image.height, &channels, 4);
    if (!data) {
        error = std::string("cannot read '") + path + "': " + stbi_failure_reason();
        return Image{};
    }
    image.rgba.assign(data, data + 4 * std::size_t(image.width) * std::size_t(image.height));
    stbi_image_free(data);
    return image;
}

ImageDiff compareImages(const Image& expected, const Image& actual, int threshold) {
    ImageDiff d;
    d.sameSize = expected.width == actual.width && expected.height == actual.height && !expected.empty() &&
                 expected.rgba.size() == actual.rgba.size();
    if (!d.sameSize) return d;
    const std::size_t pixels = std::size_t(expected.width) * std::size_t(expected.height);
    d.difference.width = expected.width;
    d.difference.height = expected.height;
    d.difference.rgba.resize(4 * pixels);
    double sum = 0.0;
    std::size_t over = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
        int worst = 0;
        for (std::size_t k = 0; k < 3; ++k) {
            const int diff = std::abs(int(expected.rgba[4 * i + k]) - int(actual.rgba[4 * i + k]));
            sum += diff;
            worst = std::max(worst, diff);
        }
        d.maxDiff = std::max(d.maxDiff, worst);
        const auto grey = std::uint8_t(std::min(255, 4 * worst));
        std::uint8_t* px = &d.difference.rgba[4 * i];
        if (worst > threshold) {
            ++over;
            px[0] = 255;
            px[1] = px[2] = std::uint8_t(grey / 4);
        } else {
            px[0] = px[1] = px[2] = grey;
        }
        px[3] = 255;
    }
    d.meanAbsDiff = sum / double(3 * pixels);
    d.fractionOver = double(over) / double(pixels);
    return d;
}

}  // namespace swept
