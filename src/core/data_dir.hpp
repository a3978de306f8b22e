#pragma once
// Where spreadsim finds what ships with it (scenarios/, tools/, data/reference/): beside an
// installed binary (`cmake --install`: <prefix>/bin/spreadsim and <prefix>/share/spreadsim) or
// Python module (<prefix>/lib/python3.X/site-packages), or else the source tree it was built
// from. So an installed spreadsim runs from any folder and a built one from its build tree.
#include <filesystem>

namespace spreadsim {

std::filesystem::path data_dir();
// The reference study's tables (data/reference/): installed, or the configured folder.
std::filesystem::path reference_dir();

}  // namespace spreadsim
