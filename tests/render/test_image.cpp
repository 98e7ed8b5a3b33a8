// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <filesystem>

#include "render/image.h"

namespace ts::render {
namespace {

Image gradient(int w, int h) {
    Image img(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            std::uint8_t* p = img.at(x, y);
            p[0] = std::uint8_t(x * 255 / std::max(w - 1, 1));
            p[1] = std::uint8_t(y * 255 / std::max(h - 1, 1));
            p[2] = std::uint8_t((x + y) % 256);
            p[3] = 255;
        }
    return img;
}

TEST(Image, PngRoundTripIsExact) {
    const Image img = gradient(37, 21);
    const auto path = (std::filesystem::temp_directory_path() / "ts_render_roundtrip.png").string();
    ASSERT_TRUE(writePng(img, path).has_value());
    auto back = readPng(path);
    ASSERT_TRUE(back.has_value()) << back.error().format();
    EXPECT_EQ(*back, img);
    std::filesystem::remove(path);
}

TEST(Image, ReadingGarbageIsAnError) {
    const auto path = (std::filesystem::temp_directory_path() / "ts_render_garbage.png").string();
    {
        std::FILE* f = std::fopen(path.c_str(), "wb");
        ASSERT_NE(f, nullptr);
        std::fputs("not a png at all", f);
        std::fclose(f);
    }
    auto r = readPng(path);
    ASSERT_FALSE(r.has_value());
    EXPECT_EQ(r.error().code, core::ErrorCode::BadInput);
    EXPECT_FALSE(readPng(path + ".missing").has_value());
    std::filesystem::remove(path);
}

TEST(Image, ComparisonToleratesSmallDifferences) {
    const Image a = gradient(100, 100);
    Image b = a;
    // 8/255 on every pixel: within the channel tolerance.
    for (auto& v : b.pixels)
        v = std::uint8_t(std::min(255, v + 8));
    auto c = compareImages(a, b);
    EXPECT_TRUE(c.matches);
    EXPECT_EQ(c.differingPixels, 0u);
    // 50 pixels (0.5 %) far off: still within the share; 51 is not.
    Image d = a;
    for (int i = 0; i < 50; ++i)
        d.at(i, 0)[0] = std::uint8_t(d.at(i, 0)[0] ^ 0x80);
    c = compareImages(a, d);
    EXPECT_EQ(c.differingPixels, 50u);
    EXPECT_TRUE(c.matches);
    d.at(0, 1)[1] = std::uint8_t(d.at(0, 1)[1] ^ 0x80);
    c = compareImages(a, d);
    EXPECT_EQ(c.differingPixels, 51u);
    EXPECT_FALSE(c.matches);
    EXPECT_EQ(c.maxChannelDelta, 128);
    const Image diff = diffImage(a, d);
    EXPECT_GT(diff.at(0, 1)[0], 200);
    EXPECT_EQ(diff.at(0, 1)[1], 0);
    EXPECT_EQ(diff.at(5, 5)[0], diff.at(5, 5)[1]); // unchanged pixels are grey
}

TEST(Image, DifferentSizesNeverMatch) {
    auto c = compareImages(gradient(10, 10), gradient(10, 11));
    EXPECT_FALSE(c.sizeMatches);
    EXPECT_FALSE(c.matches);
}

} // namespace
} // namespace ts::render
