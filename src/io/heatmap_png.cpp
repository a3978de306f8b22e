#include "io/heatmap_png.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "core/error.hpp"
#include "io/bitmap_font.hpp"
#include "io/colour_map.hpp"

namespace spreadsim::io {
namespace {

constexpr int kTextScale = 2;
constexpr int kTitleScale = 3;
constexpr long kMaxPlotSide = 1600;  // the longer side of the plot lies in (800, 1600] px
constexpr long kMargin = 16;
constexpr long kGap = 8;
constexpr long kTickLength = 6;
constexpr long kBarWidth = 28;
constexpr long kMinBarHeight = 240;  // a flat plot still gets a readable colour bar
constexpr long kLabelHeight = kCellHeight * kTextScale;
constexpr long kTitleHeight = kCellHeight * kTitleScale;
constexpr Rgb kBlack{0, 0, 0};
constexpr Rgb kWhite{255, 255, 255};
constexpr Rgb kNanGrey{160, 160, 160};  // not in viridis, so missing data cannot pass for a value

// A linear scale in displayed units with its ticks and their labels.
struct Axis {
  double lo = 0.0, hi = 1.0;
  std::vector<double> ticks;
  std::vector<std::string> labels;
  double fraction(double value) const { return (value - lo) / (hi - lo); }
};

// Everything the drawing needs, decided once: scales, then the layout that fits their labels.
struct Plan {
  Axis x, y, colour;
  HeatmapLayout layout;
  long title_x = 0, y_label_y = 0, colour_label_x = 0, colour_label_y = 0;
};

void check_input(const analysis::Map2D& map, const HeatmapStyle& style) {
  if (map.nx == 0 || map.ny == 0 || map.values.size() != map.nx * map.ny)
    throw Error("heatmap: map is empty or its values do not match " + std::to_string(map.nx) +
                " x " + std::to_string(map.ny) + " pixels");
  const auto positive = [](double v) { return std::isfinite(v) && v > 0.0; };
  if (!positive(map.pixel_x_m) || !positive(map.pixel_y_m))
    throw Error("heatmap: pixel size must be positive");
  if (!positive(style.axis_scale) || !std::isfinite(style.value_scale))
    throw Error("heatmap: axis_scale must be positive and value_scale finite");
  if (style.min && style.max && !(*style.min < *style.max))
    throw Error("heatmap: colour range min must be below max");
}

// Fewest decimals that print every multiple of `step` exactly.
int decimals_for(double step) {
  for (int decimals = 0; decimals < 12; ++decimals) {
    const double scaled = step * std::pow(10.0, decimals);
    if (std::abs(scaled - std::round(scaled)) < 1e-6 * scaled) return decimals;
  }
  return 12;
}

std::string format_tick(double value, double step) {
  if (std::abs(value) < 1e-9 * step) value = 0.0;  // no "-0"
  char text[48];
  std::snprintf(text, sizeof text, "%.*f", decimals_for(step), value);
  return text;
}

Axis make_axis(double lo, double hi, std::size_t max_ticks) {
  Axis axis{lo, hi, nice_ticks(lo, hi, max_ticks), {}};
  const double step = axis.ticks.size() > 1 ? axis.ticks[1] - axis.ticks[0] : 1.0;
  for (const double tick : axis.ticks) axis.labels.push_back(format_tick(tick, step));
  return axis;
}

// The displayed colour range: the style's bounds, else the finite values of the map; widened
// when empty so that the scale stays defined.
std::pair<double, double> colour_range(const analysis::Map2D& map, const HeatmapStyle& style) {
  double lo = INFINITY, hi = -INFINITY;
  for (const double v : map.values) {
    const double shown = v * style.value_scale;
    if (!std::isfinite(shown)) continue;
    lo = std::min(lo, shown);
    hi = std::max(hi, shown);
  }
  if (lo > hi) {  // no finite value at all
    lo = 0.0;
    hi = 1.0;
  }
  lo = style.min.value_or(lo);
  hi = style.max.value_or(hi);
  if (!(hi > lo)) {
    const double magnitude = std::max(std::abs(lo), std::abs(hi));
    const double widening = magnitude > 0.0 ? 0.1 * magnitude : 1.0;
    if (style.min && !style.max) {
      hi = lo + widening;
    } else if (style.max && !style.min) {
      lo = hi - widening;
    } else {
      lo -= widening / 2;
      hi += widening / 2;
    }
  }
  return {lo, hi};
}

// One screen pixel per metre-per-pixel `s` in both directions keeps the physical aspect ratio.
// Small maps get an integer number of screen pixels per (smaller) map pixel; maps too large for
// kMaxPlotSide are sampled every k-th pixel.
std::pair<long, long> plot_size(const analysis::Map2D& map) {
  const double pixel = std::min(map.pixel_x_m, map.pixel_y_m);
  const double cells_long = std::max(map.width_m(), map.height_m()) / pixel;
  const double max_side = static_cast<double>(kMaxPlotSide);
  const double metres_per_screen_pixel = cells_long <= max_side
                                             ? pixel / std::floor(max_side / cells_long + 1e-9)
                                             : pixel * std::ceil(cells_long / max_side - 1e-9);
  const auto side = [&](double extent) {
    return std::max(1L, std::lround(extent / metres_per_screen_pixel));
  };
  return {side(map.width_m()), side(map.height_m())};
}

long widest(const std::vector<std::string>& labels) {
  std::size_t width = 0;
  for (const auto& label : labels) width = std::max(width, text_width(label, kTextScale));
  return static_cast<long>(width);
}

// The most ticks (up to 8) whose labels, side by side along `length_px` pixels of axis, do not
// touch: a narrow plot gets fewer x ticks, a flat one fewer y ticks, and one too short for two
// labels keeps only its first tick.
Axis fitted_axis(double lo, double hi, long length_px, bool labels_side_by_side) {
  for (std::size_t max_ticks = 8;; --max_ticks) {
    Axis axis = make_axis(lo, hi, max_ticks);
    if (axis.ticks.size() < 2) return axis;
    const double spacing = axis.fraction(axis.ticks[1]) - axis.fraction(axis.ticks[0]);
    const long label_extent = labels_side_by_side ? widest(axis.labels) + kGap : kLabelHeight;
    if (spacing * static_cast<double>(length_px) >= static_cast<double>(label_extent + kGap))
      return axis;
    if (max_ticks > 2) continue;
    return Axis{lo, hi, {axis.ticks.front()}, {axis.labels.front()}};
  }
}

long bar_height(long plot_h) {
  return std::max(plot_h, kMinBarHeight);
}

std::string x_label(const HeatmapStyle& style) {
  return "x [" + style.axis_unit + "]";
}
std::string y_label(const HeatmapStyle& style) {
  return "y [" + style.axis_unit + "]";
}
long text_long(const std::string& text, int scale = kTextScale) {
  return static_cast<long>(text_width(text, scale));
}

// Left to right: y label, y tick labels, plot, colour bar, its tick labels, colour label. Top to
// bottom: title, plot (and bar), x tick labels, x label. Rotated labels hang from the plot's top
// when longer than it, and the image grows to hold them.
void place(Plan& plan, long plot_w, long plot_h, const HeatmapStyle& style) {
  const long text_h = kLabelHeight;
  const long top = kMargin + (style.title.empty() ? 0 : kTitleHeight + 2 * kGap);
  const long left = kMargin + text_h + kGap + widest(plan.y.labels) + kGap / 2 + kTickLength;
  PixelRect& plot = plan.layout.plot;
  plot = {left, top, plot_w, plot_h};

  PixelRect& bar = plan.layout.colour_bar;
  const long bar_x = left + plot_w + std::max(3 * kGap, widest(plan.x.labels) / 2 + kGap);
  bar = {bar_x, top, kBarWidth, bar_height(plot_h)};
  plan.colour_label_x =
      bar.x + bar.width + kTickLength + kGap / 2 + widest(plan.colour.labels) + kGap;

  const auto hang = [&](long length, long centre) { return std::max(top, centre - length / 2); };
  plan.y_label_y = hang(text_long(y_label(style)), plot.y + plot.height / 2);
  plan.colour_label_y = hang(text_long(style.colour_label), bar.y + bar.height / 2);
  const long title_w = text_long(style.title, kTitleScale);
  plan.title_x = std::max(kMargin, plot.x + plot.width / 2 - title_w / 2);

  const long below_plot = kTickLength + kGap / 2 + text_h + kGap + text_h;
  const long bottom = std::max({plot.y + plot.height + below_plot, bar.y + bar.height + text_h / 2,
                                plan.y_label_y + text_long(y_label(style)),
                                plan.colour_label_y + text_long(style.colour_label)});
  const long right = std::max(plan.colour_label_x + text_h, plan.title_x + title_w);
  plan.layout.width = static_cast<std::size_t>(right + kMargin);
  plan.layout.height = static_cast<std::size_t>(bottom + kMargin);
}

Plan make_plan(const analysis::Map2D& map, const HeatmapStyle& style) {
  check_input(map, style);
  const auto [plot_w, plot_h] = plot_size(map);
  const double x0 = map.origin_x_m * style.axis_scale, y0 = map.origin_y_m * style.axis_scale;
  Plan plan;
  plan.x = fitted_axis(x0, x0 + map.width_m() * style.axis_scale, plot_w, true);
  plan.y = fitted_axis(y0, y0 + map.height_m() * style.axis_scale, plot_h, false);
  const auto [colour_lo, colour_hi] = colour_range(map, style);
  plan.colour = fitted_axis(colour_lo, colour_hi, bar_height(plot_h), false);
  place(plan, plot_w, plot_h, style);
  return plan;
}

// Each screen pixel shows the map pixel under its centre; y runs upwards, so the top screen row
// shows the last map row.
void draw_cells(RgbImage& image, const analysis::Map2D& map, const HeatmapStyle& style,
                const Plan& plan) {
  const PixelRect& plot = plan.layout.plot;
  const auto cell = [](long screen, long screen_size, std::size_t cells) {
    const auto i = static_cast<std::size_t>((static_cast<double>(screen) + 0.5) /
                                            static_cast<double>(screen_size) * cells);
    return std::min(i, cells - 1);
  };
  for (long row = 0; row < plot.height; ++row) {
    const std::size_t iy = map.ny - 1 - cell(row, plot.height, map.ny);
    for (long column = 0; column < plot.width; ++column) {
      const double shown = map.at(cell(column, plot.width, map.nx), iy) * style.value_scale;
      const Rgb colour = std::isnan(shown) ? kNanGrey : viridis(plan.colour.fraction(shown));
      image.set_pixel(plot.x + column, plot.y + row, colour);
    }
  }
}

// A one-pixel frame just outside `rect`, so it hides no cell.
void draw_frame(RgbImage& image, const PixelRect& rect) {
  image.fill_rect(rect.x - 1, rect.y - 1, rect.width + 2, 1, kBlack);
  image.fill_rect(rect.x - 1, rect.y + rect.height, rect.width + 2, 1, kBlack);
  image.fill_rect(rect.x - 1, rect.y, 1, rect.height, kBlack);
  image.fill_rect(rect.x + rect.width, rect.y, 1, rect.height, kBlack);
}

// Screen row of `fraction` of a vertical scale over `rect`, 0 at its bottom edge.
long row_of(const PixelRect& rect, double fraction) {
  return rect.y + rect.height - std::lround(fraction * static_cast<double>(rect.height));
}

// Centre the cap height of a label on a tick.
long label_top(long tick_row) {
  return tick_row - 7 * kTextScale / 2;
}

void draw_x_axis(RgbImage& image, const Plan& plan, const std::string& label) {
  const PixelRect& plot = plan.layout.plot;
  const long axis_row = plot.y + plot.height;
  for (std::size_t i = 0; i < plan.x.ticks.size(); ++i) {
    const long column =
        plot.x + std::lround(plan.x.fraction(plan.x.ticks[i]) * static_cast<double>(plot.width));
    image.fill_rect(column, axis_row, 1, kTickLength + 1, kBlack);
    const long width = text_long(plan.x.labels[i]);
    draw_text(image, column - width / 2, axis_row + kTickLength + kGap / 2, plan.x.labels[i],
              kTextScale, kBlack);
  }
  const long label_row = axis_row + kTickLength + kGap / 2 + kLabelHeight + kGap;
  draw_text(image, plot.x + plot.width / 2 - text_long(label) / 2, label_row, label, kTextScale,
            kBlack);
}

// Ticks and right-aligned labels on the left of `rect` (the plot's y axis).
void draw_left_ticks(RgbImage& image, const PixelRect& rect, const Axis& axis) {
  for (std::size_t i = 0; i < axis.ticks.size(); ++i) {
    const long row = row_of(rect, axis.fraction(axis.ticks[i]));
    image.fill_rect(rect.x - 1 - kTickLength, row, kTickLength, 1, kBlack);
    const long right = rect.x - 1 - kTickLength - kGap / 2;
    draw_text(image, right - text_long(axis.labels[i]), label_top(row), axis.labels[i], kTextScale,
              kBlack);
  }
}

// Ticks and left-aligned labels on the right of `rect` (the colour bar's scale).
void draw_right_ticks(RgbImage& image, const PixelRect& rect, const Axis& axis) {
  for (std::size_t i = 0; i < axis.ticks.size(); ++i) {
    const long row = row_of(rect, axis.fraction(axis.ticks[i]));
    image.fill_rect(rect.x + rect.width + 1, row, kTickLength, 1, kBlack);
    draw_text(image, rect.x + rect.width + 1 + kTickLength + kGap / 2, label_top(row),
              axis.labels[i], kTextScale, kBlack);
  }
}

void draw_colour_bar(RgbImage& image, const Plan& plan) {
  const PixelRect& bar = plan.layout.colour_bar;
  for (long row = 0; row < bar.height; ++row) {
    const double t = 1.0 - (static_cast<double>(row) + 0.5) / static_cast<double>(bar.height);
    image.fill_rect(bar.x, bar.y + row, bar.width, 1, viridis(t));
  }
  draw_frame(image, bar);
  draw_right_ticks(image, bar, plan.colour);
}

void draw_labels(RgbImage& image, const Plan& plan, const HeatmapStyle& style) {
  draw_text(image, plan.title_x, kMargin, style.title, kTitleScale, kBlack);
  draw_text_upwards(image, kMargin, plan.y_label_y, y_label(style), kTextScale, kBlack);
  draw_text_upwards(image, plan.colour_label_x, plan.colour_label_y, style.colour_label, kTextScale,
                    kBlack);
}

}  // namespace

std::vector<double> nice_ticks(double lo, double hi, std::size_t max_ticks) {
  if (!(hi > lo) || !std::isfinite(hi - lo)) return {lo};
  max_ticks = std::max<std::size_t>(max_ticks, 1);
  const double most = static_cast<double>(max_ticks);
  // Start ten times finer than needed and coarsen through 1, 2, 2.5, 5 x 10^k; each step at
  // most doubles, so the first one giving <= max_ticks ticks gives >= max_ticks / 2.
  const double start = std::pow(10.0, std::floor(std::log10((hi - lo) / most)) - 1.0);
  for (double decade = start;; decade *= 10.0) {
    for (const double mantissa : {1.0, 2.0, 2.5, 5.0}) {
      const double step = mantissa * decade;
      const double first = std::ceil(lo / step - 1e-9), last = std::floor(hi / step + 1e-9);
      if (last - first + 1.0 > most) continue;
      // Count with an integer: for a range tiny beside its values k + 1 may round to k.
      std::vector<double> ticks;
      const auto count = static_cast<long>(last - first + 1.0);
      for (long k = 0; k < count; ++k) ticks.push_back((first + static_cast<double>(k)) * step);
      return ticks;
    }
  }
}

HeatmapLayout heatmap_layout(const analysis::Map2D& map, const HeatmapStyle& style) {
  return make_plan(map, style).layout;
}

RgbImage render_heatmap(const analysis::Map2D& map, const HeatmapStyle& style) {
  const Plan plan = make_plan(map, style);
  RgbImage image(plan.layout.width, plan.layout.height, kWhite);
  draw_cells(image, map, style, plan);
  draw_frame(image, plan.layout.plot);
  draw_x_axis(image, plan, x_label(style));
  draw_left_ticks(image, plan.layout.plot, plan.y);
  draw_colour_bar(image, plan);
  draw_labels(image, plan, style);
  return image;
}

void write_heatmap_png(const std::filesystem::path& file, const analysis::Map2D& map,
                       const HeatmapStyle& style) {
  RgbImage image;
  try {
    image = render_heatmap(map, style);
  } catch (const Error& e) {
    throw Error(file.string() + ": " + e.what());
  }
  write_png_rgb(file, image);
}

}  // namespace spreadsim::io
