#include "spreadsim/source_commit.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::build_info {

const char* commit() {
  return SPREADSIM_SOURCE_COMMIT;
}

}  // namespace spreadsim::build_info
