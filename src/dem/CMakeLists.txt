add_library(spreadsim_dem particles.cpp driven_axis.cpp material.cpp contact_law.cpp neighbour_list.cpp simulation.cpp close_pairs.cpp close_pair_refresh.cpp body_surface.cpp body_candidates.cpp work_split.cpp surface_energy_scatter.cpp)
target_link_libraries(spreadsim_dem PUBLIC spreadsim_core spreadsim_geometry spreadsim_motion OpenMP::OpenMP_CXX)
