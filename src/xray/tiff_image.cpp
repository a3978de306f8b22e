#include "xray/tiff_image.hpp"

#include <tiffio.h>

#include <cmath>
#include <cstdarg>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>

#include "core/error.hpp"

namespace spreadsim::xray {
namespace {

// libtiff reports through callbacks; per-handle handlers keep the message with the file it
// belongs to (and off stderr), so that the Error thrown can say what went wrong.
int keep_error(TIFF*, void* user_data, const char* module, const char* format, va_list arguments) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, arguments);
  auto& message = *static_cast<std::string*>(user_data);
  message = (module && *module ? std::string(module) + ": " : std::string()) + text;
  return 1;
}
int ignore_warning(TIFF*, void*, const char*, const char*, va_list) {
  return 1;
}

class TiffFile {
 public:
  TiffFile(const std::filesystem::path& file, const char* mode) : file_(file) {
    TIFFOpenOptions* options = TIFFOpenOptionsAlloc();
    TIFFOpenOptionsSetErrorHandlerExtR(options, keep_error, &message_);
    TIFFOpenOptionsSetWarningHandlerExtR(options, ignore_warning, nullptr);
    tiff_ = TIFFOpenExt(file.c_str(), mode, options);
    TIFFOpenOptionsFree(options);
    if (!tiff_) fail(*mode == 'r' ? "cannot read as TIFF" : "cannot write");
  }
  ~TiffFile() {
    if (tiff_) TIFFClose(tiff_);
  }
  TiffFile(const TiffFile&) = delete;
  TiffFile& operator=(const TiffFile&) = delete;

  TIFF* get() const { return tiff_; }
  std::string& message() { return message_; }
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(file_.string() + ": " + what + (message_.empty() ? "" : " (" + message_ + ")"));
  }

 private:
  std::filesystem::path file_;
  std::string message_;
  TIFF* tiff_ = nullptr;
};

// Calls f(T{}) with the C++ type of a TIFF sample format and width; false if there is none.
template <typename F>
bool with_sample_type(std::uint16_t format, std::uint16_t bits, F f) {
  switch (format * 100 + bits) {
    case SAMPLEFORMAT_UINT * 100 + 8:
      f(std::uint8_t{});
      return true;
    case SAMPLEFORMAT_UINT * 100 + 16:
      f(std::uint16_t{});
      return true;
    case SAMPLEFORMAT_UINT * 100 + 32:
      f(std::uint32_t{});
      return true;
    case SAMPLEFORMAT_INT * 100 + 8:
      f(std::int8_t{});
      return true;
    case SAMPLEFORMAT_INT * 100 + 16:
      f(std::int16_t{});
      return true;
    case SAMPLEFORMAT_INT * 100 + 32:
      f(std::int32_t{});
      return true;
    case SAMPLEFORMAT_IEEEFP * 100 + 32:
      f(float{});
      return true;
    case SAMPLEFORMAT_IEEEFP * 100 + 64:
      f(double{});
      return true;
    default:
      return false;
  }
}

// Converts `count` samples of type T (native byte order, as libtiff hands them over) to doubles.
template <typename T>
void decode(const unsigned char* raw, std::size_t count, double* out) {
  for (std::size_t i = 0; i < count; ++i) {
    T value;
    std::memcpy(&value, raw + i * sizeof(T), sizeof(T));
    out[i] = static_cast<double>(value);
  }
}

using RowDecoder = void (*)(const unsigned char*, std::size_t, double*);

struct PageLayout {
  std::uint32_t width = 0, height = 0;
  RowDecoder decode = nullptr;
  std::size_t sample_bytes = 0;
};

PageLayout page_layout(TiffFile& tif, const std::string& page) {
  PageLayout layout;
  std::uint16_t samples = 1, bits = 1, format = SAMPLEFORMAT_UINT,
                photometric = PHOTOMETRIC_MINISBLACK;
  TIFFGetField(tif.get(), TIFFTAG_IMAGEWIDTH, &layout.width);
  TIFFGetField(tif.get(), TIFFTAG_IMAGELENGTH, &layout.height);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetField(tif.get(), TIFFTAG_PHOTOMETRIC, &photometric);
  if (layout.width == 0 || layout.height == 0) tif.fail(page + ": empty image");
  if (samples != 1)
    tif.fail(page + ": " + std::to_string(samples) + " samples per pixel; expected a grey image");
  if (photometric != PHOTOMETRIC_MINISBLACK)
    tif.fail(page + ": photometric interpretation " + std::to_string(photometric) +
             "; expected grey min-is-black (1), where a larger value is more intensity");
  const bool known = with_sample_type(format, bits, [&](auto sample) {
    using T = decltype(sample);
    layout.decode = &decode<T>;
    layout.sample_bytes = sizeof(T);
  });
  if (!known)
    tif.fail(page + ": " + std::to_string(bits) + "-bit samples of format " +
             std::to_string(format) +
             " are not supported (8/16/32-bit integers, 32/64-bit floats)");
  return layout;
}

void read_strips(TiffFile& tif, const PageLayout& layout, Image& image, const std::string& page) {
  std::vector<unsigned char> row(static_cast<std::size_t>(TIFFScanlineSize64(tif.get())));
  if (row.size() < layout.width * layout.sample_bytes) tif.fail(page + ": inconsistent row size");
  for (std::uint32_t r = 0; r < layout.height; ++r) {
    if (TIFFReadScanline(tif.get(), row.data(), r, 0) < 0)
      tif.fail(page + ": cannot read row " + std::to_string(r) + " (truncated or corrupt file?)");
    image.values.resize(std::size_t{r + 1} * layout.width);
    layout.decode(row.data(), layout.width, &image.at(0, r));
  }
}

// A header can claim tiles of gigabytes for a page of a few pixels; a tile buffer is allocated
// before any tile is read, so a tile may not hold more than the page rounded up to 16 pixels a
// side (tiles come in multiples of 16), or than a megapixel (a tile size writers use for any
// page).
constexpr std::uint64_t max_tile_pixels_beyond_page = std::uint64_t{1} << 20;

std::uint64_t rounded_to_16(std::uint32_t pixels) {
  return (std::uint64_t{pixels} + 15) / 16 * 16;
}

void read_tiles(TiffFile& tif, const PageLayout& layout, Image& image, const std::string& page) {
  std::uint32_t tile_width = 0, tile_height = 0;
  TIFFGetField(tif.get(), TIFFTAG_TILEWIDTH, &tile_width);
  TIFFGetField(tif.get(), TIFFTAG_TILELENGTH, &tile_height);
  const std::uint64_t tile_bytes = TIFFTileSize64(tif.get());
  const std::uint64_t most_pixels = std::max(
      rounded_to_16(layout.width) * rounded_to_16(layout.height), max_tile_pixels_beyond_page);
  if (tile_bytes > most_pixels * layout.sample_bytes)
    tif.fail(page + ": tiles of " + std::to_string(tile_width) + " x " +
             std::to_string(tile_height) + " pixels (" + std::to_string(tile_bytes) +
             " bytes) for a page of " + std::to_string(layout.width) + " x " +
             std::to_string(layout.height) + " (corrupt file?)");
  std::vector<unsigned char> tile(static_cast<std::size_t>(tile_bytes));
  if (tile_width == 0 || tile.size() < std::size_t{tile_width} * tile_height * layout.sample_bytes)
    tif.fail(page + ": inconsistent tile size");
  for (std::uint32_t y = 0; y < layout.height; y += tile_height)
    for (std::uint32_t x = 0; x < layout.width; x += tile_width) {
      if (x == 0)
        image.values.resize(std::size_t{std::min(layout.height - y, tile_height) + y} *
                            layout.width);
      if (TIFFReadTile(tif.get(), tile.data(), x, y, 0, 0) < 0)
        tif.fail(page + ": cannot read the tile at (" + std::to_string(x) + ", " +
                 std::to_string(y) + ") (truncated or corrupt file?)");
      const std::uint32_t columns = std::min(tile_width, layout.width - x);
      for (std::uint32_t r = 0; r < tile_height && y + r < layout.height; ++r)
        layout.decode(tile.data() + std::size_t{r} * tile_width * layout.sample_bytes, columns,
                      &image.at(x, y + r));
    }
}

// A header of a few bytes can claim 65535 x 65535 pixels, so a page grows as its rows are read
// rather than being allocated first; and a stack may hold 32 pages of a 4096 x 4096 detector,
// and no more.
constexpr std::uint64_t max_stack_pixels = std::uint64_t{1} << 29;

// Metres per unit of ImageJ's description line "unit=...", the unit it gives resolutions in when
// the TIFF's own unit is none; 0 for none or an unknown one.
double imagej_unit_m(TiffFile& tif) {
  char* description = nullptr;
  if (!TIFFGetField(tif.get(), TIFFTAG_IMAGEDESCRIPTION, &description) || !description) return 0.0;
  std::istringstream lines(description);
  for (std::string line; std::getline(lines, line);) {
    if (line.rfind("unit=", 0) != 0) continue;
    const std::string unit = line.substr(5);
    if (unit == "micron" || unit == "um" || unit == "\xC2\xB5m" || unit == "\\u00B5m") return 1e-6;
    if (unit == "nm") return 1e-9;
    if (unit == "mm") return 1e-3;
    if (unit == "cm") return 1e-2;
  }
  return 0.0;
}

std::optional<double> pixel_size(TiffFile& tif) {
  float x = 0.0f, y = 0.0f;
  std::uint16_t unit = RESUNIT_INCH;
  if (!TIFFGetField(tif.get(), TIFFTAG_XRESOLUTION, &x) || !(x > 0.0f) || !std::isfinite(x))
    return std::nullopt;
  if (!TIFFGetField(tif.get(), TIFFTAG_YRESOLUTION, &y)) y = x;
  if (y != x)
    return std::nullopt;  // not square: the maps need square pixels, so --pixel-um decides
  TIFFGetFieldDefaulted(tif.get(), TIFFTAG_RESOLUTIONUNIT, &unit);
  const double unit_m = unit == RESUNIT_CENTIMETER ? 1e-2
                        : unit == RESUNIT_INCH     ? 0.0254
                                                   : imagej_unit_m(tif);
  if (unit_m == 0.0) return std::nullopt;
  return unit_m / x;
}

Image read_page(TiffFile& tif, const std::string& page, std::uint64_t& stack_pixels) {
  const PageLayout layout = page_layout(tif, page);
  stack_pixels += std::uint64_t{layout.width} * layout.height;
  if (stack_pixels > max_stack_pixels)
    tif.fail(page + ": " + std::to_string(layout.width) + " x " + std::to_string(layout.height) +
             " pixels take the stack past spreadsim's limit of " +
             std::to_string(max_stack_pixels) + " pixels (4 GiB as doubles)");
  Image image;
  image.width = layout.width;
  image.height = layout.height;
  image.pixel_m = pixel_size(tif);
  if (TIFFIsTiled(tif.get())) {
    read_tiles(tif, layout, image, page);
  } else {
    read_strips(tif, layout, image, page);
  }
  return image;
}

// Rounds to T, refusing what T cannot hold; floats take the value as it is.
template <typename T>
T encode(double value, const TiffFile& tif, const std::string& page) {
  if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(value);
  } else {
    const double rounded = std::round(value);
    if (!(rounded >= std::numeric_limits<T>::min() && rounded <= std::numeric_limits<T>::max()))
      tif.fail(page + ": value " + std::to_string(value) + " outside the range of " +
               std::to_string(sizeof(T) * 8) + "-bit samples");
    return static_cast<T>(rounded);
  }
}

std::pair<std::uint16_t, std::uint16_t> format_and_bits(TiffSampleFormat format) {
  switch (format) {
    case TiffSampleFormat::uint8:
      return {SAMPLEFORMAT_UINT, 8};
    case TiffSampleFormat::uint16:
      return {SAMPLEFORMAT_UINT, 16};
    case TiffSampleFormat::float32:
      break;
  }
  return {SAMPLEFORMAT_IEEEFP, 32};
}

void write_tags(TiffFile& tif, const Image& image, const TiffWriteOptions& o, std::uint16_t page,
                std::uint16_t pages) {
  TIFF* t = tif.get();
  const auto [format, bits] = format_and_bits(o.format);
  TIFFSetField(t, TIFFTAG_IMAGEWIDTH, static_cast<std::uint32_t>(image.width));
  TIFFSetField(t, TIFFTAG_IMAGELENGTH, static_cast<std::uint32_t>(image.height));
  TIFFSetField(t, TIFFTAG_SAMPLESPERPIXEL, std::uint16_t{1});
  TIFFSetField(t, TIFFTAG_BITSPERSAMPLE, bits);
  TIFFSetField(t, TIFFTAG_SAMPLEFORMAT, format);
  TIFFSetField(t, TIFFTAG_PHOTOMETRIC, PHOTOMETRIC_MINISBLACK);
  TIFFSetField(t, TIFFTAG_PLANARCONFIG, PLANARCONFIG_CONTIG);
  TIFFSetField(t, TIFFTAG_COMPRESSION, COMPRESSION_NONE);
  TIFFSetField(t, TIFFTAG_ROWSPERSTRIP, TIFFDefaultStripSize(t, 0));
  if (pages > 1) {
    TIFFSetField(t, TIFFTAG_SUBFILETYPE, FILETYPE_PAGE);
    TIFFSetField(t, TIFFTAG_PAGENUMBER, page, pages);
  }
  if (o.pixel_m > 0.0) {
    TIFFSetField(t, TIFFTAG_RESOLUTIONUNIT, RESUNIT_CENTIMETER);
    TIFFSetField(t, TIFFTAG_XRESOLUTION, static_cast<float>(0.01 / o.pixel_m));
    TIFFSetField(t, TIFFTAG_YRESOLUTION, static_cast<float>(0.01 / o.pixel_m));
  }
  if (!o.description.empty()) TIFFSetField(t, TIFFTAG_IMAGEDESCRIPTION, o.description.c_str());
}

void write_page(TiffFile& tif, const Image& image, const TiffWriteOptions& o, std::size_t index,
                std::size_t pages) {
  const std::string page = "page " + std::to_string(index + 1);
  if (image.width == 0 || image.height == 0 || image.values.size() != image.width * image.height)
    tif.fail(page + ": empty image or values that do not match its size");
  write_tags(tif, image, o, static_cast<std::uint16_t>(index), static_cast<std::uint16_t>(pages));
  const auto [format, bits] = format_and_bits(o.format);
  with_sample_type(format, bits, [&](auto sample) {
    using T = decltype(sample);
    std::vector<T> row(image.width);
    for (std::size_t r = 0; r < image.height; ++r) {
      for (std::size_t c = 0; c < image.width; ++c) row[c] = encode<T>(image.at(c, r), tif, page);
      if (TIFFWriteScanline(tif.get(), row.data(), static_cast<std::uint32_t>(r), 0) < 0)
        tif.fail(page + ": cannot write row " + std::to_string(r));
    }
  });
  if (!TIFFWriteDirectory(tif.get())) tif.fail(page + ": cannot write the directory");
}

}  // namespace

std::vector<Image> read_tiff(const std::filesystem::path& file) {
  TiffFile tif(file, "r");
  std::vector<Image> pages;
  std::uint64_t stack_pixels = 0;
  do {
    pages.push_back(read_page(tif, "page " + std::to_string(pages.size() + 1), stack_pixels));
    tif.message().clear();
  } while (TIFFReadDirectory(tif.get()));
  // TIFFReadDirectory also returns 0 for a damaged next directory: only an error says which.
  if (!tif.message().empty()) tif.fail("page " + std::to_string(pages.size() + 1) + ": unreadable");
  return pages;
}

void write_tiff(const std::filesystem::path& file, const std::vector<Image>& pages,
                const TiffWriteOptions& options) {
  if (pages.empty()) throw Error(file.string() + ": no image to write");
  if (pages.size() > std::numeric_limits<std::uint16_t>::max())
    throw Error(file.string() + ": too many pages");
  TiffFile tif(file, "w");
  for (std::size_t k = 0; k < pages.size(); ++k)
    write_page(tif, pages[k], options, k, pages.size());
}

}  // namespace spreadsim::xray
