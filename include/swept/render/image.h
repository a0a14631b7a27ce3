// RGBA images: PNG encoding and the comparison golden-image tests use.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace swept {

/// An 8-bit RGBA image, rows top to bottom.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;  ///< 4 * width * height bytes

    [[nodiscard]] bool empty() const noexcept { return width <= 0 || height <= 0; }
    [[nodiscard]] const std::uint8_t* pixel(int x, int y) const noexcept {
        return rgba.data() + 4 * (std::size_t(y) * std::size_t(width) + std::size_t(x));
    }
};

/// The image as a PNG file's bytes (stb_image_write); empty on failure.
[[nodiscard]] std::vector<std::uint8_t> encodePng(const Image& image);

/// Host memory encodePng and writePng hold besides the image, in bytes, for
/// a budget computed before the image exists (see image.cpp).
[[nodiscard]] std::uint64_t pngEncodeBytes(int width, int height) noexcept;

/// Writes the image as PNG through an AtomicFile: the file is complete or
/// untouched. False with `error` set on failure.
[[nodiscard]] bool writePng(const std::string& path, const Image& image, std::string& error);

/// Reads a PNG (or any format stb_image reads) as RGBA; an empty image with
/// `error` set on failure.
[[nodiscard]] Image readPng(const std::string& path, std::string& error);

/// Per-pixel difference statistics of two images of the same size. The
/// difference of a pixel is the largest absolute difference of its R, G, B
/// channels (0..255).
struct ImageDiff {
    bool sameSize = false;
    double meanAbsDiff = 0.0;   ///< mean over pixels and R, G, B channels, 0..255
    double fractionOver = 0.0;  ///< fraction of pixels whose difference exceeds the threshold
    int maxDiff = 0;            ///< largest pixel difference
    Image difference;           ///< grey: 4x the pixel difference, red where over the threshold
};

/// Compares `actual` to `expected`; `threshold` is the pixel difference
/// above which a pixel counts in fractionOver.
[[nodiscard]] ImageDiff compareImages(const Image& expected, const Image& actual, int threshold = 24);

}  // namespace swept
