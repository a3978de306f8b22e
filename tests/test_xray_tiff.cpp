// TIFF images through libtiff: round trips of 8/16-bit and float pages and multi-page stacks,
// files written here with libtiff directly (tiled, compressed, signed), and broken files that
// must fail with the file named.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <tiffio.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "xray/exposures.hpp"
#include "xray/tiff_image.hpp"
#include "xray_test_support.hpp"

namespace spreadsim::xray {
namespace {

namespace fs = std::filesystem;

class XrayTiff : public test::ScratchFolderTest {};

Image ramp(std::size_t width, std::size_t height, double step, double offset = 0.0) {
  Image image(width, height);
  for (std::size_t i = 0; i < image.size(); ++i)
    image.values[i] = offset + step * static_cast<double>(i);
  return image;
}

// A grey page opened with libtiff for writing: its size and sample width set, the rest to the
// caller. Null when the file cannot be opened.
TIFF* open_grey_page(const fs::path& file, std::uint32_t width, std::uint32_t height,
                     std::uint16_t bits) {
  TIFF* t = TIFFOpen(file.c_str(), "w");
  if (!t) return nullptr;
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, width);
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, height);
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, 1);
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  return t;
}

// A 16-bit signed, LZW-compressed, tiled page written with libtiff's own calls, so the reader is
// not only checked against the writer of this code base.
void write_tiled_int16(const fs::path& file, std::uint32_t width, std::uint32_t height,
                       const std::vector<std::int16_t>& values) {
  TIFF* t = open_grey_page(file, width, height, 16);
  ASSERT_NE(t, nullptr);
  TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, SAMPLEFORMAT_INT);
  TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_LZW);
  TIFFSetField(t, TIFFTAG_TILEWIDTH, 16);
  TIFFSetField(t, TIFFTAG_TILELENGTH, 16);
  std::vector<std::int16_t> tile(16 * 16);
  for (std::uint32_t y = 0; y < height; y += 16)
    for (std::uint32_t x = 0; x < width; x += 16) {
      std::fill(tile.begin(), tile.end(), std::int16_t{0});
      for (std::uint32_t r = 0; r < 16 && y + r < height; ++r)
        for (std::uint32_t c = 0; c < 16 && x + c < width; ++c)
          tile[r * 16 + c] = values[(y + r) * width + x + c];
      ASSERT_GE(TIFFWriteTile(t, tile.data(), x, y, 0, 0), 0);
    }
  TIFFClose(t);
}

void expect_error_naming(const std::function<void()>& action, const fs::path& file,
                         const std::string& what) {
  try {
    action();
    ADD_FAILURE() << "no error for " << file;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
}

TEST_F(XrayTiff, EightAndSixteenBitPagesRoundTripExactly) {
  const Image bytes = ramp(17, 5, 3.0);         // 0 .. 252
  const Image words = ramp(31, 9, 233.0, 7.0);  // up to 64 786
  write_tiff(dir_ / "u8.tif", {bytes}, {TiffSampleFormat::uint8});
  write_tiff(dir_ / "u16.tif", {words}, {TiffSampleFormat::uint16, 10e-6, "counts"});
  const auto u8 = read_tiff(dir_ / "u8.tif");
  const auto u16 = read_tiff(dir_ / "u16.tif");
  ASSERT_EQ(u8.size(), 1u);
  ASSERT_EQ(u16.size(), 1u);
  EXPECT_EQ(u8[0].width, 17u);
  EXPECT_EQ(u8[0].height, 5u);
  EXPECT_EQ(u8[0].values, bytes.values);
  EXPECT_EQ(u16[0].values, words.values);
}

TEST_F(XrayTiff, FloatPagesKeepSinglePrecisionAndStacksKeepTheirOrder) {
  std::vector<Image> pages;
  for (int k = 0; k < 3; ++k) pages.push_back(ramp(8, 6, 0.125, 1000.0 * k + 0.1));
  write_tiff(dir_ / "stack.tif", pages);
  const auto back = read_tiff(dir_ / "stack.tif");
  ASSERT_EQ(back.size(), 3u);
  for (int k = 0; k < 3; ++k)
    for (std::size_t i = 0; i < pages[k].size(); ++i)
      EXPECT_EQ(back[k].values[i], static_cast<double>(static_cast<float>(pages[k].values[i])));
}

TEST_F(XrayTiff, ReadsTiledCompressedSignedImagesWrittenByLibtiff) {
  std::vector<std::int16_t> values(40 * 21);
  for (std::size_t i = 0; i < values.size(); ++i)
    values[i] = static_cast<std::int16_t>(i * 37 % 30000);
  write_tiled_int16(dir_ / "tiled.tif", 40, 21, values);
  const auto pages = read_tiff(dir_ / "tiled.tif");
  ASSERT_EQ(pages.size(), 1u);
  ASSERT_EQ(pages[0].width, 40u);
  ASSERT_EQ(pages[0].height, 21u);
  for (std::size_t i = 0; i < values.size(); ++i) ASSERT_EQ(pages[0].values[i], values[i]) << i;
}

TEST_F(XrayTiff, MeanAndSumOfAStack) {
  write_tiff(dir_ / "stack.tif", {Image(4, 3, 10.0), Image(4, 3, 30.0)},
             {TiffSampleFormat::uint16});
  const Frame mean = load_frame(dir_ / "stack.tif", StackMode::mean);
  const Frame sum = load_frame(dir_ / "stack.tif", StackMode::sum);
  EXPECT_EQ(mean.pages, 2u);
  EXPECT_EQ(mean.image.values, std::vector<double>(12, 20.0));
  EXPECT_EQ(sum.image.values, std::vector<double>(12, 40.0));
}

TEST_F(XrayTiff, TruncatedFilesAreErrorsNamingThem) {
  // Pixels cut short behind an intact directory (one strip, so the first row already fails).
  test::write_cut_tiff(dir_ / "short.tif", 32, 16, 32 * 7 + 5);
  expect_error_naming([&] { read_tiff(dir_ / "short.tif"); }, dir_ / "short.tif",
                      "page 1: cannot read row 0");
  expect_error_naming([&] { read_tiff(dir_ / "short.tif"); }, dir_ / "short.tif",
                      "got 229 bytes, expected 512");
  // libtiff puts the directory last, so a cut file of its own has lost it.
  write_tiff(dir_ / "full.tif", {ramp(64, 64, 1.0)}, {TiffSampleFormat::uint16});
  fs::copy_file(dir_ / "full.tif", dir_ / "cut.tif");
  fs::resize_file(dir_ / "cut.tif", fs::file_size(dir_ / "full.tif") / 2);
  expect_error_naming([&] { read_tiff(dir_ / "cut.tif"); }, dir_ / "cut.tif",
                      "cannot read as TIFF");
  // A stack cut inside its second page: the first page's directory points past the end.
  write_tiff(dir_ / "stack.tif", {ramp(64, 64, 1.0), ramp(64, 64, 2.0)},
             {TiffSampleFormat::uint16});
  fs::copy_file(dir_ / "stack.tif", dir_ / "cut-stack.tif");
  fs::resize_file(dir_ / "cut-stack.tif", fs::file_size(dir_ / "stack.tif") - 100);
  expect_error_naming([&] { read_tiff(dir_ / "cut-stack.tif"); }, dir_ / "cut-stack.tif",
                      "page 2: unreadable");
}

// A page of 30000 x 30000 pixels (7 GB as doubles) that holds one row: refused before the pixels
// are allocated, as the TIFF fuzz target's inputs of a few bytes claim the same.
// An 8-bit page of `side` x `side` pixels that holds its first row only.
void write_square_page_with_one_row(const fs::path& file, std::uint32_t side) {
  TIFF* t = open_grey_page(file, side, side, 8);
  ASSERT_NE(t, nullptr);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, 1);
  std::vector<std::uint8_t> row(side, 7);
  ASSERT_GE(TIFFWriteScanline(t, row.data(), 0, 0), 0);
  TIFFClose(t);
}

long peak_resident_kib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

// Headers of a few bytes can claim pages of gigabytes (the TIFF fuzz target's finding): a page
// beyond the stack limit is refused at once, and one within it grows only as its rows are read.
TEST_F(XrayTiff, AClaimedPageSizeAllocatesNothingTheFileDoesNotHold) {
  write_square_page_with_one_row(dir_ / "huge.tif", 30000);
  expect_error_naming(
      [&] { read_tiff(dir_ / "huge.tif"); }, dir_ / "huge.tif",
      "page 1: 30000 x 30000 pixels take the stack past spreadsim's limit of 536870912 pixels");
  write_square_page_with_one_row(dir_ / "large.tif", 20000);  // 3.2 GB as doubles
  const long before_kib = peak_resident_kib();
  expect_error_naming([&] { read_tiff(dir_ / "large.tif"); }, dir_ / "large.tif",
                      "page 1: cannot read row 1");
  EXPECT_LT(peak_resident_kib() - before_kib, 100'000) << "the claimed pixels were allocated";
}

// A page of 20 x 20 pixels whose header claims tiles of 4096 x 4096 (32 MiB each at 16 bits).
void write_page_with_huge_tiles(const fs::path& file) {
  TIFF* t = open_grey_page(file, 20, 20, 16);
  ASSERT_NE(t, nullptr);
  TIFFSetField(t, TIFFTAG_TILEWIDTH, 4096);
  TIFFSetField(t, TIFFTAG_TILELENGTH, 4096);
  std::vector<std::uint16_t> tile(std::size_t{4096} * 4096, 7);
  ASSERT_GE(TIFFWriteTile(t, tile.data(), 0, 0, 0, 0), 0);
  TIFFClose(t);
}

TEST_F(XrayTiff, ClaimedTilesFarLargerThanTheirPageAreRefusedBeforeTheyAreAllocated) {
  write_page_with_huge_tiles(dir_ / "tiles.tif");
  expect_error_naming([&] { read_tiff(dir_ / "tiles.tif"); }, dir_ / "tiles.tif",
                      "page 1: tiles of 4096 x 4096 pixels (33554432 bytes) for a page of 20 x 20");
}

// ImageJ writes no TIFF unit but "unit=micron" in its description, the resolution in pixels per
// micron.
void write_imagej_page(const fs::path& file, float pixels_per_unit, const char* unit_line) {
  TIFF* t = open_grey_page(file, 4, 1, 8);
  ASSERT_NE(t, nullptr);
  TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, RESUNIT_NONE);
  TIFFSetField(t, TIFFTAG_XRESOLUTION, pixels_per_unit);
  TIFFSetField(t, TIFFTAG_YRESOLUTION, pixels_per_unit);
  const std::string description = std::string("ImageJ=1.54f\n") + unit_line + "\n";
  TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, description.c_str());
  std::vector<std::uint8_t> row(4, 7);
  ASSERT_GE(TIFFWriteScanline(t, row.data(), 0, 0), 0);
  TIFFClose(t);
}

TEST_F(XrayTiff, ThePixelSizeIsReadFromTheResolutionTags) {
  write_tiff(dir_ / "cm.tif", {ramp(4, 2, 1.0)}, {TiffSampleFormat::uint16, 5e-6});
  ASSERT_TRUE(read_tiff(dir_ / "cm.tif").front().pixel_m);
  EXPECT_NEAR(*read_tiff(dir_ / "cm.tif").front().pixel_m, 5e-6, 1e-12);
  write_imagej_page(dir_ / "imagej.tif", 0.4f, "unit=micron");
  ASSERT_TRUE(read_tiff(dir_ / "imagej.tif").front().pixel_m);
  EXPECT_NEAR(*read_tiff(dir_ / "imagej.tif").front().pixel_m, 2.5e-6, 1e-12);
  write_imagej_page(dir_ / "pixel.tif", 1.0f, "unit=pixel");  // no length: no size
  EXPECT_FALSE(read_tiff(dir_ / "pixel.tif").front().pixel_m);
  write_tiff(dir_ / "plain.tif", {ramp(4, 2, 1.0)}, {TiffSampleFormat::uint16});
  EXPECT_FALSE(read_tiff(dir_ / "plain.tif").front().pixel_m);
}

TEST_F(XrayTiff, NotATiffIsAnErrorNamingIt) {
  const fs::path file = write("image.tif", "P2\n2 2\n255\n0 1 2 3\n");
  expect_error_naming([&] { read_tiff(file); }, file, "cannot read as TIFF");
}

TEST_F(XrayTiff, NegativeIntensityIsAnErrorNamingFilePageAndPixel) {
  std::vector<std::int16_t> values(20 * 20, 500);
  values[3 * 20 + 7] = -12;  // row 3, column 7
  write_tiled_int16(dir_ / "signed.tif", 20, 20, values);
  expect_error_naming([&] { load_frame(dir_ / "signed.tif", StackMode::mean); },
                      dir_ / "signed.tif", "page 1, pixel (7, 3): intensity -12");
}

TEST_F(XrayTiff, StackPagesOfDifferentSizesAreAnError) {
  write_tiff(dir_ / "mixed.tif", {Image(4, 3, 1.0), Image(3, 4, 1.0)}, {TiffSampleFormat::uint8});
  expect_error_naming([&] { load_frame(dir_ / "mixed.tif", StackMode::mean); }, dir_ / "mixed.tif",
                      "page 2 is 3 x 4 pixels");
}

TEST_F(XrayTiff, ValuesOutsideAnIntegerFormatAreRefusedNotClipped) {
  expect_error_naming(
      [&] { write_tiff(dir_ / "big.tif", {Image(2, 2, 70000.0)}, {TiffSampleFormat::uint16}); },
      dir_ / "big.tif", "outside the range of 16-bit samples");
}

}  // namespace
}  // namespace spreadsim::xray
