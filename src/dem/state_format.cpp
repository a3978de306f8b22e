#include "dem/state_format.hpp"

#include <string>

#include "core/error.hpp"

namespace spreadsim::dem {

void check_state_format(const BinaryReader& in, std::uint64_t format) {
  if (format < kStateFormatWithoutAxes || format > kStateFormat)
    throw Error(in.source() + ": checkpoint format " + std::to_string(format) +
                ", this spreadsim reads formats " + std::to_string(kStateFormatWithoutAxes) +
                " to " + std::to_string(kStateFormat) +
                " (a checkpoint of another version: run the case again)");
}

}  // namespace spreadsim::dem
