#include "dem/simulation.hpp"

namespace spreadsim::dem {

template class BasicSimulation<CpuForceLoop>;

}  // namespace spreadsim::dem
