// SPDX-License-Identifier: Apache-2.0
#include "render/image.h"

#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "core/text_file.h"

namespace ts::render {

core::Status writePng(const Image& image, const std::string& path) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height) * 4)
        return core::fail(core::badInput("cannot write '" + path + "': the image is empty"));
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    png.width = png_uint_32(image.width);
    png.height = png_uint_32(image.height);
    png.format = PNG_FORMAT_RGBA;
    png_alloc_size_t size = 0;
    if (!png_image_write_to_memory(&png, nullptr, &size, 0, image.pixels.data(), 0, nullptr))
        return core::fail(core::internalError("libpng: " + std::string(png.message)));
    std::string bytes(size, '\0');
    if (!png_image_write_to_memory(&png, bytes.data(), &size, 0, image.pixels.data(), 0, nullptr))
        return core::fail(core::internalError("libpng: " + std::string(png.message)));
    bytes.resize(size);
    return core::writeFileAtomic(path, bytes);
}

core::Result<Image> readPng(const std::string& path) {
    auto bytes = core::readTextFile(path, 512u << 20);
    if (!bytes) return core::fail(bytes.error());
    png_image png;
    std::memset(&png, 0, sizeof png);
    png.version = PNG_IMAGE_VERSION;
    if (!png_image_begin_read_from_memory(&png, bytes->data(), bytes->size()))
        return core::fail(
            core::badInput("'" + path + "' is not a readable PNG: " + std::string(png.message)));
    png.format = PNG_FORMAT_RGBA;
    if (png.width == 0 || png.height == 0 || png.width > 32768 || png.height > 32768) {
        png_image_free(&png);
        return core::fail(core::badInput("'" + path + "' has an unsupported size"));
    }
    Image image(int(png.width), int(png.height));
    if (!png_image_finish_read(&png, nullptr, image.pixels.data(), 0, nullptr)) {
        png_image_free(&png);
        return core::fail(core::badInput("'" + path + "': " + std::string(png.message)));
    }
    return image;
}

std::string ImageComparison::summary() const {
    if (!sizeMatches) return "the image sizes differ";
    char text[160];
    std::snprintf(text, sizeof text, "%zu pixels (%.3f %%) differ, largest channel delta %d",
                  differingPixels, differingFraction * 100.0, maxChannelDelta);
    return text;
}

ImageComparison compareImages(const Image& expected, const Image& actual,
                              const ImageTolerance& tolerance) {
    ImageComparison c;
    c.sizeMatches = expected.width == actual.width && expected.height == actual.height &&
                    expected.pixels.size() == actual.pixels.size();
    if (!c.sizeMatches) return c;
    const std::size_t n = expected.pixels.size() / 4;
    for (std::size_t i = 0; i < n; ++i) {
        int worst = 0;
        for (int k = 0; k < 4; ++k)
            worst = std::max(worst, std::abs(int(expected.pixels[i * 4 + std::size_t(k)]) -
                                             int(actual.pixels[i * 4 + std::size_t(k)])));
        c.maxChannelDelta = std::max(c.maxChannelDelta, worst);
        if (worst > tolerance.maxChannelDelta) ++c.differingPixels;
    }
    c.differingFraction = n == 0 ? 0.0 : double(c.differingPixels) / double(n);
    c.matches = c.differingFraction <= tolerance.maxDifferingFraction;
    return c;
}

Image diffImage(const Image& expected, const Image& actual, const ImageTolerance& tolerance) {
    Image out(expected.width, expected.height);
    if (expected.pixels.size() != actual.pixels.size()) return out;
    const std::size_t n = expected.pixels.size() / 4;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint8_t* e = expected.pixels.data() + i * 4;
        const std::uint8_t* a = actual.pixels.data() + i * 4;
        int worst = 0;
        for (int k = 0; k < 4; ++k)
            worst = std::max(worst, std::abs(int(e[k]) - int(a[k])));
        std::uint8_t* o = out.pixels.data() + i * 4;
        if (worst > tolerance.maxChannelDelta) {
            o[0] = std::uint8_t(std::min(255, 128 + worst));
            o[1] = 0;
            o[2] = 0;
        } else {
            const auto grey = std::uint8_t((int(e[0]) + int(e[1]) + int(e[2])) / 6 + 40);
            o[0] = o[1] = o[2] = grey;
        }
        o[3] = 255;
    }
    return out;
}

} // namespace ts::render
