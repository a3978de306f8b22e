// Writes the generated seed inputs of the fuzz targets into OUT/<target>/ (scripts/fuzz.sh adds
// the scenarios and particle tables of the repository): small valid files of every kind the
// readers accept, so that the fuzzers start from inputs that get past the first checks.
#include <cmath>
#include <fstream>
#include <iostream>
#include <iterator>
#include <numbers>
#include <string>

#include "actuator/trace.hpp"
#include "checkpoint_fixture.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "io/checkpoint.hpp"
#include "io/particle_table.hpp"
#include "io/vtk_writer.hpp"
#include "xray/tiff_image.hpp"

namespace fs = std::filesystem;
using namespace spreadsim;

namespace {

std::string bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_checkpoints(const fs::path& folder) {
  const auto simulation = fuzz::checkpoint_simulation();
  for (int s = 0; s < 20; ++s) simulation->step();
  io::write_checkpoint(folder / "current.bin", *simulation, {{0.0, 1e-5}, 1.5}, {0, "seed"});
  // The first format: its magic, then the same state without header.
  const std::string current = bytes_of(folder / "current.bin");
  const std::size_t header = 16 + 24;
  std::ofstream(folder / "first_format.bin", std::ios::binary)
      << std::string("spreadsim-ckpt1") << '\0' << current.substr(header);
  io::write_particle_csv(folder.parent_path() / "particle_table" / "fixture.csv",
                         simulation->particles());
  // A frame as runs write it, for the frame reader of `analyze`.
  const fs::path frames = folder.parent_path() / "frame_series";
  io::FrameSeries series(frames);
  series.write(simulation->particles(), simulation->contact_counts(), simulation->time());
  for (const auto& entry : fs::recursive_directory_iterator(frames))
    if (entry.path().extension() == ".vtp")
      fs::copy_file(entry.path(), folder.parent_path() / "vtp_frame" / entry.path().filename());
  fs::remove_all(frames);
  // The ASCII frames of earlier versions, which analyze still reads.
  std::ofstream(folder.parent_path() / "vtp_frame" / "ascii.vtp")
      << "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"2\"><Points>"
         "<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">"
         "0 0 1e-5 2e-5 0 1e-5</DataArray></Points><PointData>"
         "<DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">2e-5 2e-5</DataArray>"
         "</PointData></Piece></PolyData></VTKFile>\n";
}

void write_tiffs(const fs::path& folder) {
  xray::Image image(5, 3);
  for (std::size_t k = 0; k < image.size(); ++k)
    image.values[k] = static_cast<double>(k * 13 % 200);
  xray::write_tiff(folder / "uint8.tif", {image}, {xray::TiffSampleFormat::uint8});
  xray::write_tiff(folder / "uint16_two_pages.tif", {image, image},
                   {xray::TiffSampleFormat::uint16, 1e-5, "counts"});
  xray::write_tiff(folder / "float32.tif", {image}, {xray::TiffSampleFormat::float32});
}

void write_stls(const fs::path& folder) {
  const geometry::TriangleMesh plate =
      geometry::make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  geometry::write_stl_ascii(folder / "plate_ascii.stl", plate);
  geometry::write_stl_binary(folder / "plate_binary.stl", plate);
}

void write_trace(const fs::path& folder) {
  actuator::Trace trace;
  for (int k = 0; k < 64; ++k) {
    trace.time_s.push_back(k / 8000.0);
    trace.position_m.push_back(25e-6 * std::sin(2.0 * std::numbers::pi * 1000.0 * k / 8000.0));
  }
  actuator::write_trace(folder / "sine.csv", trace);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seeds OUT\n";
    return 2;
  }
  const fs::path out = argv[1];
  for (const char* target :
       {"checkpoint", "particle_table", "vtp_frame", "tiff", "stl", "actuator_trace", "scenario"})
    fs::create_directories(out / target);
  write_checkpoints(out / "checkpoint");
  write_tiffs(out / "tiff");
  write_stls(out / "stl");
  write_trace(out / "actuator_trace");
  return 0;
}
