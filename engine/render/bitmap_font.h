// SPDX-License-Identifier: Apache-2.0
#pragma once

// A built-in 5x7 pixel font for printable ASCII, so labels render off-screen without a font
// library. Each glyph is 7 rows of 5 bits, bit 4 the leftmost pixel.

#include <array>
#include <cstdint>
#include <string_view>

namespace ts::render {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 7;
inline constexpr int kGlyphAdvance = 6;    ///< pixels from one character to the next
inline constexpr int kGlyphLineHeight = 9; ///< pixels from one line to the next

using Glyph = std::array<std::uint8_t, kGlyphHeight>;

/// The glyph for c; characters outside ' '..'~' map to '?'.
[[nodiscard]] const Glyph& glyph(char c);
/// Index of c in the font's table (0 = ' '), with the same fallback.
[[nodiscard]] int glyphIndex(char c);
inline constexpr int kGlyphCount = 95;

/// Width and height in pixels of one line of text at an integer scale.
[[nodiscard]] inline int textWidth(std::string_view text, int scale) {
    return text.empty() ? 0 : (int(text.size()) * kGlyphAdvance - 1) * scale;
}
[[nodiscard]] inline int textHeight(int scale) {
    return kGlyphHeight * scale;
}

} // namespace ts::render
