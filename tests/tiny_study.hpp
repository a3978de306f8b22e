#pragma once
// The base scenario of the study tests: two particles falling in a 1 mm box, optionally onto a
// floor, written to DIR/tiny/ (base.toml, particles.csv); cases of it take milliseconds.
#include <filesystem>
#include <fstream>
#include <string>

namespace spreadsim::test {

inline std::filesystem::path write_tiny_base(const std::filesystem::path& dir,
                                             const std::string& duration_s,
                                             bool with_floor = true) {
  const auto folder = dir / "tiny";
  std::filesystem::create_directories(folder);
  std::ofstream(folder / "particles.csv")
      << "id,x,y,z,diameter\n1,0.5e-3,0.5e-3,0.1e-3,30e-6\n2,0.3e-3,0.5e-3,0.2e-3,30e-6\n";
  std::ofstream(folder / "base.toml")
      << "[domain]\nmin_m = [0.0, 0.0, 0.0]\nmax_m = [1e-3, 1e-3, 1e-3]\n"
      << "[simulation]\nduration_s = " << duration_s << "\n[particles]\nfile = \"particles.csv\"\n"
      << (with_floor
              ? "[[walls]]\ntype = \"plane\"\npoint_m = [0.0, 0.0, 0.0]\nnormal = [0.0, 0.0, 1.0]\n"
              : "");
  return folder / "base.toml";
}

}  // namespace spreadsim::test
