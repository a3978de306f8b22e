#pragma once
// A tiny built-in bitmap font for labelling pictures without a font library: 5 x 7 pixel glyphs
// (descenders two rows lower) in a 6 x 9 cell, digits, upper- and lower-case Latin letters and
// the punctuation needed for numbers and units. Spell Greek letters out ("um").
#include <cstddef>
#include <string_view>

#include "io/png_image.hpp"

namespace spreadsim::io {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 9;  // 7 rows above the baseline and 2 for descenders
inline constexpr int kCellWidth = kGlyphWidth + 1;
inline constexpr int kCellHeight = kGlyphHeight;

// Whether `c` has a glyph; other characters are drawn as an outlined box so they stay visible.
bool has_glyph(char c);

// Size in pixels of `text` drawn horizontally at `scale` (no spacing after the last glyph).
std::size_t text_width(std::string_view text, int scale = 1);
inline std::size_t text_height(int scale = 1) {
  return static_cast<std::size_t>(kCellHeight * scale);
}

// Draws `text` with its top-left corner at (x, y); pixels off the image are clipped.
void draw_text(RgbImage& image, long x, long y, std::string_view text, int scale, Rgb colour);

// Draws `text` rotated 90 degrees anticlockwise, reading upwards as on a y-axis label; (x, y) is
// the top-left corner of its box, text_height(scale) wide and text_width(text, scale) tall.
void draw_text_upwards(RgbImage& image, long x, long y, std::string_view text, int scale,
                       Rgb colour);

}  // namespace spreadsim::io
