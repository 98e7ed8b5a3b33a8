// SPDX-License-Identifier: Apache-2.0
#pragma once

// RGBA8 images, PNG files (libpng) and tolerant image comparison for snapshot tests.

#include <cstdint>
#include <string>
#include <vector>

#include "core/result.h"

namespace ts::render {

struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> pixels; ///< RGBA, 8 bits per channel, top row first

    Image() = default;
    Image(int w, int h) : width(w), height(h), pixels(std::size_t(w) * std::size_t(h) * 4, 0) {}

    [[nodiscard]] const std::uint8_t* at(int x, int y) const {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
    [[nodiscard]] std::uint8_t* at(int x, int y) {
        return pixels.data() + (std::size_t(y) * std::size_t(width) + std::size_t(x)) * 4;
    }
    friend bool operator==(const Image&, const Image&) = default;
};

/// Writes an 8-bit RGBA PNG atomically (temporary file, then rename).
[[nodiscard]] core::Status writePng(const Image& image, const std::string& path);
/// Reads any PNG libpng understands, converted to 8-bit RGBA.
[[nodiscard]] core::Result<Image> readPng(const std::string& path);

struct ImageTolerance {
    int maxChannelDelta = 8;             ///< a pixel differs when any channel differs by more
    double maxDifferingFraction = 0.005; ///< the images match when at most this share differs
};

struct ImageComparison {
    bool sizeMatches = false;
    bool matches = false;
    std::size_t differingPixels = 0;
    double differingFraction = 0.0;
    int maxChannelDelta = 0; ///< over all pixels

    [[nodiscard]] std::string summary() const;
};

[[nodiscard]] ImageComparison compareImages(const Image& expected, const Image& actual,
                                            const ImageTolerance& tolerance = {});

/// A picture of the differences: the expected image dimmed to grey, pixels beyond the
/// tolerance in red (brighter the larger the difference). Sizes must match.
[[nodiscard]] Image diffImage(const Image& expected, const Image& actual,
                              const ImageTolerance& tolerance = {});

} // namespace ts::render
