#pragma once
// The largest grid an analysis lays over its window. Maps and voxel strips are allocated from the
// window and the cell size the user gives, so a window in the wrong unit or a tiny cell would ask
// for terabytes (or overflow the count) after a whole simulation; the limit turns that into an
// error before any work.
#include <string>

namespace spreadsim::analysis {

inline constexpr double max_grid_cells = 1e9;

// Throws spreadsim::Error naming `what` (a key or flag) and its value in um when cells of
// `cell_m` over `length_m` x `width_m` exceed max_grid_cells.
void require_grid_within_limit(double length_m, double width_m, double cell_m,
                               const std::string& what);

}  // namespace spreadsim::analysis
