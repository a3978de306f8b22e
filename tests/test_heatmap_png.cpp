// Heatmap pictures: the PNG round trip, the viridis colour map, the bitmap font, nice ticks and a
// rendered two-valued map whose colours, proportions and colour bar are checked in the file.
#include <gtest/gtest.h>

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <string>

#include "analysis/map2d.hpp"
#include "core/error.hpp"
#include "io/bitmap_font.hpp"
#include "io/colour_map.hpp"
#include "io/heatmap_png.hpp"
#include "io/png_image.hpp"

namespace spreadsim::io {
namespace {

namespace fs = std::filesystem;

double luminance(Rgb c) {
  return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
}

// A fresh folder per test, removed afterwards.
class TempFolder {
 public:
  TempFolder() {
    static std::atomic<int> counter{0};
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ =
        fs::temp_directory_path() / ("spreadsim-test-heatmap-" + std::string(info->name()) + "-" +
                                     std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

TEST(PngImage, RoundTripIsBitExact) {
  TempFolder folder;
  const std::size_t width = 37, height = 11;  // odd sizes catch stride mistakes
  std::vector<std::uint8_t> rgb(width * height * 3);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>((i * 97) % 256);
  const fs::path file = folder.path() / "pattern.png";
  write_png_rgb(file, width, height, rgb);
  EXPECT_FALSE(fs::exists(folder.path() / "pattern.png.tmp"));
  const RgbImage back = read_png_rgb(file);
  EXPECT_EQ(back.width, width);
  EXPECT_EQ(back.height, height);
  EXPECT_EQ(back.rgb, rgb);
}

TEST(PngImage, UnwritablePathThrowsNamingTheFile) {
  const fs::path file = "/nonexistent-spreadsim-folder/picture.png";
  const std::vector<std::uint8_t> rgb(2 * 2 * 3, 0);
  try {
    write_png_rgb(file, 2, 2, rgb);
    FAIL() << "expected spreadsim::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_png_rgb(file), Error);
}

TEST(PngImage, WrongBufferSizeThrows) {
  TempFolder folder;
  EXPECT_THROW(write_png_rgb(folder.path() / "short.png", 4, 4, std::vector<std::uint8_t>(47)),
               Error);
  EXPECT_FALSE(fs::exists(folder.path() / "short.png"));
}

TEST(HeatmapColourMap, ViridisEndpoints) {
  const auto near = [](Rgb got, Rgb want, int tolerance) {
    for (int c = 0; c < 3; ++c)
      if (std::abs(int(got[c]) - int(want[c])) > tolerance) return false;
    return true;
  };
  // matplotlib's table ends; the polynomial fit gives (71, 1, 85) and (252, 231, 33): its blue
  // at t = 1 is 4 levels low, the fit's largest error at the ends.
  EXPECT_TRUE(near(viridis(0.0), {68, 1, 84}, 3));
  EXPECT_TRUE(near(viridis(1.0), {253, 231, 37}, 4));
  EXPECT_EQ(viridis(-5.0), viridis(0.0));  // clamped
  EXPECT_EQ(viridis(7.0), viridis(1.0));
}

TEST(HeatmapColourMap, LuminanceRisesMonotonically) {
  double previous = -1.0;
  for (int i = 0; i <= 10; ++i) {
    const double now = luminance(viridis(i / 10.0));
    EXPECT_GT(now, previous) << "t = " << i / 10.0;
    previous = now;
  }
}

TEST(HeatmapFont, EveryListedCharacterHasAGlyph) {
  const std::string listed =
      "0123456789.-+,:=()[]/% abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  for (const char c : listed) EXPECT_TRUE(has_glyph(c)) << "'" << c << "'";
  EXPECT_FALSE(has_glyph('~'));
}

TEST(HeatmapFont, GlyphsAreDistinctAndVisible) {
  // Draw each glyph alone and compare the pixels: no blank glyph (except space), no duplicates.
  const std::string listed =
      "0123456789.-+,:=()[]/%abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ";
  std::vector<std::vector<std::uint8_t>> drawn;
  for (const char c : listed) {
    RgbImage image(kCellWidth, kCellHeight);
    draw_text(image, 0, 0, std::string(1, c), 1, {0, 0, 0});
    EXPECT_NE(image.rgb, RgbImage(kCellWidth, kCellHeight).rgb) << "'" << c << "' is blank";
    for (std::size_t i = 0; i < drawn.size(); ++i)
      EXPECT_NE(image.rgb, drawn[i]) << "'" << c << "' looks like '" << listed[i] << "'";
    drawn.push_back(image.rgb);
  }
}

TEST(HeatmapFont, TextWidthGrowsWithLength) {
  EXPECT_EQ(text_width(""), 0u);
  EXPECT_LT(text_width("x"), text_width("x [mm]"));
  EXPECT_LT(text_width("x [mm]"), text_width("x [mm] and more"));
  EXPECT_EQ(text_width("abc", 3), 3 * text_width("abc"));
}

TEST(HeatmapFont, UpwardTextIsTheHorizontalTextRotated) {
  const std::string text = "y [mm]";
  const std::size_t w = text_width(text), h = text_height();
  RgbImage across(w, h), up(h, w);
  draw_text(across, 0, 0, text, 1, {0, 0, 0});
  draw_text_upwards(up, 0, 0, text, 1, {0, 0, 0});
  for (std::size_t u = 0; u < w; ++u)
    for (std::size_t v = 0; v < h; ++v) ASSERT_EQ(across.pixel(u, v), up.pixel(v, w - 1 - u));
}

TEST(HeatmapPng, NiceTicks) {
  const auto ticks = nice_ticks(0.0, 5.0);
  EXPECT_EQ(ticks, (std::vector<double>{0, 1, 2, 3, 4, 5}));
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {0, 1}, {0.3, 0.62}, {-17, 1234}, {2e-7, 9e-7}, {0, 2.5}, {1, 1.1}}) {
    const auto t = nice_ticks(lo, hi);
    EXPECT_GE(t.size(), 4u) << lo << ".." << hi;
    EXPECT_LE(t.size(), 8u) << lo << ".." << hi;
    EXPECT_GE(t.front(), lo - 1e-12 * std::abs(hi));
    EXPECT_LE(t.back(), hi + 1e-12 * std::abs(hi));
    const double step = t[1] - t[0];
    const double mantissa = step / std::pow(10.0, std::floor(std::log10(step) + 1e-9));
    EXPECT_TRUE(std::abs(mantissa - 1) < 1e-6 || std::abs(mantissa - 2) < 1e-6 ||
                std::abs(mantissa - 2.5) < 1e-6 || std::abs(mantissa - 5) < 1e-6)
        << "step " << step;
  }
  EXPECT_EQ(nice_ticks(3.0, 3.0).size(), 1u);
}

// A 5 mm x 1 mm window at 10 um: left half 0, right half 1.
analysis::Map2D half_and_half() {
  analysis::Map2D map(500, 100, 10e-6, 10e-6);
  for (std::size_t iy = 0; iy < map.ny; ++iy)
    for (std::size_t ix = map.nx / 2; ix < map.nx; ++ix) map.at(ix, iy) = 1.0;
  return map;
}

TEST(HeatmapPng, TwoHalvesShowDarkAndBrightAndAColourBar) {
  TempFolder folder;
  const analysis::Map2D map = half_and_half();
  const HeatmapStyle style{"Two halves", "value [-]", 1.0};
  const fs::path file = folder.path() / "halves.png";
  write_heatmap_png(file, map, style);
  ASSERT_TRUE(fs::exists(file));
  const RgbImage image = read_png_rgb(file);
  const HeatmapLayout layout = heatmap_layout(map, style);
  EXPECT_EQ(image.width, layout.width);
  EXPECT_EQ(image.height, layout.height);
  EXPECT_GT(image.width, image.height);

  // The plot keeps the 5:1 physical aspect ratio and lies within the suggested width.
  const PixelRect& plot = layout.plot;
  EXPECT_EQ(plot.width, 5 * plot.height);
  EXPECT_GE(plot.width, 800);
  EXPECT_LE(plot.width, 1600);

  const auto at = [&](long x, long y) {
    return image.pixel(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
  };
  const long mid_row = plot.y + plot.height / 2;
  EXPECT_EQ(at(plot.x + plot.width / 4, mid_row), viridis(0.0));
  EXPECT_EQ(at(plot.x + 3 * plot.width / 4, mid_row), viridis(1.0));
  EXPECT_EQ(at(plot.x - 1, mid_row), (Rgb{0, 0, 0}));  // frame

  const PixelRect& bar = layout.colour_bar;
  const long bar_column = bar.x + bar.width / 2;
  double previous = 1e9;
  for (long row = bar.y; row < bar.y + bar.height; row += 10) {
    const double now = luminance(at(bar_column, row));
    EXPECT_LT(now, previous) << "colour bar row " << row;
    previous = now;
  }
  EXPECT_NEAR(luminance(at(bar_column, bar.y)), luminance(viridis(1.0)), 3.0);
  EXPECT_NEAR(luminance(at(bar_column, bar.y + bar.height - 1)), luminance(viridis(0.0)), 3.0);
}

TEST(HeatmapPng, YRunsUpwardsAndNanIsGrey) {
  analysis::Map2D map(4, 2, 1e-3, 1e-3);                            // tiny: must be upscaled
  for (std::size_t ix = 0; ix < map.nx; ++ix) map.at(ix, 1) = 1.0;  // top row bright
  map.at(0, 0) = NAN;
  const HeatmapLayout layout = heatmap_layout(map, {});
  const RgbImage image = render_heatmap(map, {});
  const PixelRect& plot = layout.plot;
  EXPECT_GE(plot.width, 800);
  EXPECT_EQ(plot.width, 2 * plot.height);
  const auto at = [&](long x, long y) {
    return image.pixel(static_cast<std::size_t>(x), static_cast<std::size_t>(y));
  };
  EXPECT_EQ(at(plot.x + plot.width - 2, plot.y + 1), viridis(1.0));
  EXPECT_EQ(at(plot.x + plot.width - 2, plot.y + plot.height - 2), viridis(0.0));
  const Rgb nan_cell = at(plot.x + 1, plot.y + plot.height - 2);
  EXPECT_EQ(nan_cell[0], nan_cell[1]);
  EXPECT_EQ(nan_cell[1], nan_cell[2]);
}

TEST(HeatmapPng, ConstantAndAllNanMapsStillRender) {
  analysis::Map2D map(10, 10, 1e-5, 1e-5);
  EXPECT_NO_THROW(render_heatmap(map, {}));
  for (double& v : map.values) v = NAN;
  EXPECT_NO_THROW(render_heatmap(map, {}));
  HeatmapStyle from_zero;
  from_zero.min = 0.0;
  EXPECT_NO_THROW(render_heatmap(map, from_zero));
}

TEST(HeatmapPng, ErrorsNameTheFile) {
  TempFolder folder;
  const analysis::Map2D map = half_and_half();
  EXPECT_THROW(write_heatmap_png("/nonexistent-spreadsim-folder/map.png", map, {}), Error);
  HeatmapStyle reversed;
  reversed.min = 2.0;
  reversed.max = 1.0;
  const fs::path file = folder.path() / "reversed.png";
  try {
    write_heatmap_png(file, map, reversed);
    FAIL() << "expected spreadsim::Error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(file));
  EXPECT_THROW(write_heatmap_png(file, analysis::Map2D{}, {}), Error);
}

}  // namespace
}  // namespace spreadsim::io
