// spreadsim xray simulate: the X-ray images a simulated layer would give, for the very pipeline
// a measured layer goes through (spreadsim xray analyze).
#include <filesystem>
#include <iostream>

#include "io/particle_state.hpp"
#include "io/report_files.hpp"
#include "io/run_folder.hpp"
#include "process/xray_simulation.hpp"
#include "xray/tiff_image.hpp"
#include "xray/transmission.hpp"
#include "xray_options.hpp"

namespace spreadsim::cli {
namespace {

namespace fs = std::filesystem;
constexpr double um = 1e6;

struct XraySimulateArguments {
  std::string state;
  process::XraySimulationRequest request;
  std::string format = "uint16";
  std::string out;
};

void write_images(const fs::path& folder, const xray::SimulatedExposures& images,
                  const analysis::Map2D& depth, const XraySimulateArguments& a) {
  const double pixel_m = a.request.pixel_um * 1e-6;
  const xray::TiffWriteOptions counts{
      a.format == "float32" ? xray::TiffSampleFormat::float32 : xray::TiffSampleFormat::uint16,
      pixel_m, "detector counts (simulated)"};
  xray::write_tiff(folder / "powder.tif", {images.powder}, counts);
  xray::write_tiff(folder / "bare.tif", {images.bare}, counts);
  xray::write_tiff(folder / "dark.tif", {images.dark}, counts);
  analysis::Map2D depth_um = depth;
  for (double& v : depth_um.values) v *= um;
  xray::write_tiff(folder / "effective_depth_true.tif", {xray::to_image(depth_um)},
                   {xray::TiffSampleFormat::float32, pixel_m, "effective depth [um] (chord map)"});
}

void simulate(const XraySimulateArguments& a) {
  process::checked_window(a.request);
  const auto spheres = io::read_spheres(a.state);
  const auto simulation = process::simulate_xray_images(spheres, a.request, "simulate");
  const fs::path out =
      a.out.empty() ? fs::path(a.state).parent_path() / "xray_images" : fs::path(a.out);
  io::RunFolder folder(out);
  write_images(folder.path(), simulation.images, simulation.effective_depth, a);
  nlohmann::json record = simulation.record;
  record["state"] = io::absolute_path(a.state);
  record["detector"]["sample_format"] = a.format;
  io::write_json_file(folder.file("simulate.json"), record);
  folder.commit();
  std::cout << "xray images: " << out.string() << "\n"
            << "effective_depth_mean_um: " << record["effective_depth_mean_um"] << "\n";
}

void add_detector_options(CLI::App* cmd, xray::DetectorSettings& d) {
  cmd->add_option("--bare-counts", d.bare_counts,
                  "Signal of a bare-plate pixel above dark [counts] (default 20000)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--dark-counts", d.dark_counts, "Dark level of every pixel [counts] (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--photon-noise", d.photon_noise,
                "Draw the signal counts from a Poisson distribution");
  cmd->add_option("--read-noise-counts", d.read_noise_counts,
                  "Standard deviation of Gaussian read noise [counts] (default 0)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--seed", d.seed, "Seed of the noise (default 1)");
}

}  // namespace

void add_xray_simulate_command(CLI::App& xray) {
  auto a = std::make_shared<XraySimulateArguments>();
  CLI::App* cmd = xray.add_subcommand(
      "simulate", "X-ray images of a particle state: Beer-Lambert over the exact chord map");
  cmd->add_option("state", a->state, "Particle state: CSV (id,x,y,z,diameter,...) or a .vtp frame")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("--window-mm", a->request.window_mm,
                  "Imaged window x0,x1,y0,y1 [mm]; x becomes image x")
      ->required()
      ->delimiter(',')
      ->expected(4);
  cmd->add_option("--substrate-z-mm", a->request.substrate_z_mm,
                  "Height of the substrate [mm] (default 0)");
  cmd->add_option(
         "--periodic-width-mm", a->request.periodic_width_mm,
         "Period of y [mm]: spheres crossing it count on both sides (default: not periodic)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--pixel-um", a->request.pixel_um, "Pixel size [um] (default 10)")
      ->check(CLI::PositiveNumber);
  add_conversion_options(cmd, a->request.conversion);
  add_detector_options(cmd, a->request.detector);
  cmd->add_option("--format", a->format,
                  "Sample format of the images: uint16 or float32 (default uint16)")
      ->check(CLI::IsMember({"uint16", "float32"}));
  cmd->add_option("--out", a->out, "Folder to write (default: xray_images/ beside the state file)");
  cmd->callback([a] { simulate(*a); });
}

}  // namespace spreadsim::cli
