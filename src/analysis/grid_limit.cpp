#include "analysis/grid_limit.hpp"

#include <cmath>

#include "core/error.hpp"
#include "core/format.hpp"

namespace spreadsim::analysis {

void require_grid_within_limit(double length_m, double width_m, double cell_m,
                               const std::string& what) {
  const double cells = std::ceil(length_m / cell_m) * std::ceil(width_m / cell_m);
  if (!(cells <= max_grid_cells))
    throw Error(what + " = " + format_number(cell_m * 1e6) + " um makes " + format_number(cells) +
                " cells over the " + format_number(length_m * 1e3) + " x " +
                format_number(width_m * 1e3) + " mm window, more than " +
                format_number(max_grid_cells) + "; choose a larger cell or a smaller window");
}

}  // namespace spreadsim::analysis
