#include "io/bitmap_font.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>

namespace spreadsim::io {
namespace {

// The glyphs, designed for this project, drawn as sheets: each sheet row is one pixel row of all
// the sheet's glyphs side by side ('#' lit), separated by a space, so the letters can be read and
// edited in the source. Rows 0-6 stand on the baseline; rows 7-8 hold descenders.
struct GlyphSheet {
  std::string_view characters;
  std::array<std::string_view, kGlyphHeight> rows;
};

constexpr std::array<GlyphSheet, 6> kSheets{{
    {"0123456789",
     {
         ".###. ..#.. .###. .###. ...#. ##### ..##. ##### .###. .###.",
         "#...# .##.. #...# #...# ..##. #.... .#... ....# #...# #...#",
         "#..## ..#.. ....# ....# .#.#. ####. #.... ...#. #...# #...#",
         "#.#.# ..#.. ...#. ..##. #..#. ....# ####. ..#.. .###. .####",
         "##..# ..#.. ..#.. ....# ##### ....# #...# .#... #...# ....#",
         "#...# ..#.. .#... #...# ...#. #...# #...# .#... #...# ...#.",
         ".###. .###. ##### .###. ...#. .###. .###. .#... .###. .##..",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
     }},
    {".-+,:=()[]/% ",
     {
         "..... ..... ..... ..... ..... ..... ...#. .#... .###. .###. ..... ##... .....",
         "..... ..... ..#.. ..... .##.. ..... ..#.. ..#.. .#... ...#. ....# ##..# .....",
         "..... ..... ..#.. ..... .##.. ##### .#... ...#. .#... ...#. ...#. ...#. .....",
         "..... .###. ##### ..... ..... ..... .#... ...#. .#... ...#. ..#.. ..#.. .....",
         "..... ..... ..#.. ..... .##.. ##### .#... ...#. .#... ...#. .#... .#... .....",
         ".##.. ..... ..#.. .##.. .##.. ..... ..#.. ..#.. .#... ...#. #.... #..## .....",
         ".##.. ..... ..... .##.. ..... ..... ...#. .#... .###. .###. ..... ...## .....",
         "..... ..... ..... ..#.. ..... ..... ..... ..... ..... ..... ..... ..... .....",
         "..... ..... ..... .#... ..... ..... ..... ..... ..... ..... ..... ..... .....",
     }},
    {"ABCDEFGHIJKLM",
     {
         ".###. ####. .###. ###.. ##### ##### .###. #...# .###. ..### #...# #.... #...#",
         "#...# #...# #...# #..#. #.... #.... #...# #...# ..#.. ...#. #..#. #.... ##.##",
         "#...# #...# #.... #...# #.... #.... #.... #...# ..#.. ...#. #.#.. #.... #.#.#",
         "##### ####. #.... #...# ####. ####. #.### ##### ..#.. ...#. ##... #.... #.#.#",
         "#...# #...# #.... #...# #.... #.... #...# #...# ..#.. ...#. #.#.. #.... #...#",
         "#...# #...# #...# #..#. #.... #.... #...# #...# ..#.. #..#. #..#. #.... #...#",
         "#...# ####. .###. ###.. ##### #.... .#### #...# .###. .##.. #...# ##### #...#",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
     }},
    {"NOPQRSTUVWXYZ",
     {
         "#...# .###. ####. .###. ####. .#### ##### #...# #...# #...# #...# #...# #####",
         "#...# #...# #...# #...# #...# #.... ..#.. #...# #...# #...# #...# #...# ....#",
         "##..# #...# #...# #...# #...# #.... ..#.. #...# #...# #...# .#.#. .#.#. ...#.",
         "#.#.# #...# ####. #...# ####. .###. ..#.. #...# #...# #.#.# ..#.. ..#.. ..#..",
         "#..## #...# #.... #.#.# #.#.. ....# ..#.. #...# #...# #.#.# .#.#. ..#.. .#...",
         "#...# #...# #.... #..#. #..#. ....# ..#.. #...# .#.#. #.#.# #...# ..#.. #....",
         "#...# .###. #.... .##.# #...# ####. ..#.. .###. ..#.. .#.#. #...# ..#.. #####",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
         "..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... ..... .....",
     }},
    {"abcdefghijklm",
     {
         "..... #.... ..... ....# ..... ..##. ..... #.... ..#.. ...#. #.... .##.. .....",
         "..... #.... ..... ....# ..... .#... ..... #.... ..... ..... #.... ..#.. .....",
         ".###. ####. .###. .#### .###. .#... .#### #.##. .##.. ..##. #..#. ..#.. ##.#.",
         "....# #...# #.... #...# #...# ####. #...# ##..# ..#.. ...#. #.#.. ..#.. #.#.#",
         ".#### #...# #.... #...# ##### .#... #...# #...# ..#.. ...#. ##... ..#.. #.#.#",
         "#...# #...# #...# #...# #.... .#... #...# #...# ..#.. ...#. #.#.. ..#.. #.#.#",
         ".#### ####. .###. .#### .###. .#... .#### #...# .###. ...#. #..#. .###. #.#.#",
         "..... ..... ..... ..... ..... ..... ....# ..... ..... #..#. ..... ..... .....",
         "..... ..... ..... ..... ..... ..... .###. ..... ..... .##.. ..... ..... .....",
     }},
    {"nopqrstuvwxyz",
     {
         "..... ..... ..... ..... ..... ..... .#... ..... ..... ..... ..... ..... .....",
         "..... ..... ..... ..... ..... ..... .#... ..... ..... ..... ..... ..... .....",
         "#.##. .###. ####. .#### #.##. .#### ####. #...# #...# #...# #...# #...# #####",
         "##..# #...# #...# #...# ##..# #.... .#... #...# #...# #...# .#.#. #...# ...#.",
         "#...# #...# #...# #...# #.... .###. .#... #...# #...# #.#.# ..#.. #...# ..#..",
         "#...# #...# #...# #...# #.... ....# .#..# #..## .#.#. #.#.# .#.#. #...# .#...",
         "#...# .###. ####. .#### #.... ####. ..##. .##.# ..#.. .#.#. #...# .#### #####",
         "..... ..... #.... ....# ..... ..... ..... ..... ..... ..... ..... ....# .....",
         "..... ..... #.... ....# ..... ..... ..... ..... ..... ..... ..... .###. .....",
     }},
}};

// One bit per pixel, bit 4 the leftmost column.
using GlyphRows = std::array<std::uint8_t, kGlyphHeight>;
using GlyphTable = std::array<std::optional<GlyphRows>, 128>;

GlyphRows parse_glyph(const GlyphSheet& sheet, std::size_t index) {
  GlyphRows glyph{};
  for (std::size_t row = 0; row < glyph.size(); ++row) {
    const std::string_view line = sheet.rows[row];
    if (line.size() != sheet.characters.size() * kCellWidth - 1)
      throw std::logic_error("bitmap font: sheet row of the wrong width for \"" +
                             std::string(sheet.characters) + "\"");
    for (std::size_t column = 0; column < kGlyphWidth; ++column)
      if (line[index * kCellWidth + column] == '#') glyph[row] |= 1u << (kGlyphWidth - 1 - column);
  }
  return glyph;
}

const GlyphTable& glyph_table() {
  static const GlyphTable table = [] {
    GlyphTable result{};
    for (const GlyphSheet& sheet : kSheets)
      for (std::size_t i = 0; i < sheet.characters.size(); ++i)
        result[static_cast<unsigned char>(sheet.characters[i])] = parse_glyph(sheet, i);
    return result;
  }();
  return table;
}

// An outlined box over the cap height: an unsupported character shows up instead of vanishing.
constexpr GlyphRows kMissingGlyph{0x1f, 0x11, 0x11, 0x11, 0x11, 0x11, 0x1f, 0, 0};

const GlyphRows& glyph_for(char c) {
  const auto code = static_cast<unsigned char>(c);
  if (code >= glyph_table().size() || !glyph_table()[code]) return kMissingGlyph;
  return *glyph_table()[code];
}

// Calls plot(u, v) for every lit pixel of the text laid out horizontally, u to the right and v
// downwards from the top-left corner; the two drawing directions differ only in how they map
// (u, v) onto the image.
template <class Plot>
void for_each_lit_pixel(std::string_view text, int scale, Plot plot) {
  long cell_left = 0;
  for (const char c : text) {
    const GlyphRows& glyph = glyph_for(c);
    for (int row = 0; row < kGlyphHeight; ++row)
      for (int column = 0; column < kGlyphWidth; ++column)
        if (glyph[row] & (1u << (kGlyphWidth - 1 - column)))
          for (int dv = 0; dv < scale; ++dv)
            for (int du = 0; du < scale; ++du)
              plot(cell_left + column * scale + du, static_cast<long>(row * scale + dv));
    cell_left += kCellWidth * scale;
  }
}

}  // namespace

bool has_glyph(char c) {
  const auto code = static_cast<unsigned char>(c);
  return code < glyph_table().size() && glyph_table()[code].has_value();
}

std::size_t text_width(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return static_cast<std::size_t>((text.size() * kCellWidth - 1) * scale);
}

void draw_text(RgbImage& image, long x, long y, std::string_view text, int scale, Rgb colour) {
  for_each_lit_pixel(text, scale, [&](long u, long v) { image.set_pixel(x + u, y + v, colour); });
}

void draw_text_upwards(RgbImage& image, long x, long y, std::string_view text, int scale,
                       Rgb colour) {
  // Anticlockwise: the start of the text at the bottom, the tops of the glyphs facing left.
  const long length = static_cast<long>(text_width(text, scale));
  for_each_lit_pixel(text, scale,
                     [&](long u, long v) { image.set_pixel(x + v, y + length - 1 - u, colour); });
}

}  // namespace spreadsim::io
