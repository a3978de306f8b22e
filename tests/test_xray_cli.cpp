// spreadsim xray end to end: a known particle state through `xray simulate` and back through
// `xray analyze` recovers its effective depth; bad images fail with the file named and no folder;
// `xray fit-wavelength` prints the fitted constant.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

#include "analysis/effective_depth.hpp"
#include "cli_fixture.hpp"
#include "io/particle_state.hpp"
#include "xray/tiff_image.hpp"
#include "xray_test_support.hpp"

namespace spreadsim::xray {
namespace {

namespace fs = std::filesystem;

class XrayCli : public test::CliTest {
 protected:
  nlohmann::json json(const fs::path& file) const {
    return nlohmann::json::parse(std::ifstream(file));
  }
  // The chord-map mean of the lattice at 2.5 um pixels, as the simulated images encode it.
  double true_mean_depth_um() const {
    const auto depth = analysis::effective_depth_map(io::read_spheres(dir_ / "lattice.csv"),
                                                     {0.0, 1e-3, 0.0, 0.5e-3}, 2.5e-6);
    double sum = 0.0;
    for (const double v : depth.values) sum += v;
    return sum / static_cast<double>(depth.size()) * 1e6;
  }
  // The lattice's images at 2.5 um pixels through `xray simulate` (with `detector` options) into
  // images/, then `xray analyze` into xray/; returns xray.json. Both convert with `conversion`
  // unless `analyzed_with` is given.
  nlohmann::json simulate_and_analyze(const std::string& conversion, const std::string& detector,
                                      const std::string& analyzed_with = "") {
    const fs::path images = dir_ / "images";
    const std::string analysis = analyzed_with.empty() ? conversion : analyzed_with;
    EXPECT_EQ(run("xray simulate " + write_lattice().string() + " --window-mm 0,1,0,0.5" +
                  " --pixel-um 2.5 " + conversion + " " + detector + " --out " + images.string()),
              0)
        << stderr_text();
    EXPECT_EQ(run("xray analyze --powder " + (images / "powder.tif").string() + " --bare " +
                  (images / "bare.tif").string() + " --dark " + (images / "dark.tif").string() +
                  " --pixel-um 2.5 " + analysis + " --nominal-thickness-um 25 --no-plots --out " +
                  (dir_ / "xray").string()),
              0)
        << stderr_text();
    return json(dir_ / "xray" / "xray.json");
  }
};

TEST_F(XrayCli, SimulateThenAnalyzeRecoversTheEffectiveDepth) {
  const fs::path images = dir_ / "images", out = dir_ / "xray";
  const auto m = simulate_and_analyze("--energy-kev 30", "--format float32");
  const double truth = true_mean_depth_um();
  EXPECT_NEAR(m["effective_depth_mean_um"].get<double>(), truth, 1e-4);
  EXPECT_NEAR(json(images / "simulate.json")["effective_depth_mean_um"].get<double>(), truth, 1e-9);
  EXPECT_NEAR(truth, 25.0 * std::numbers::pi / 6.0, 0.15);
  EXPECT_NEAR(m["packing_fraction_mean"].get<double>(), truth / 25.0, 1e-5);
  EXPECT_EQ(m["transmission_clamped_pixels"], 0);
  EXPECT_EQ(m["pixels"][0], 400);
  EXPECT_EQ(m["pixels"][1], 200);
  for (const char* key : {"coverage", "effective_depth_mean_covered_um", "variance_um2",
                          "psd_peak_wavelength_mm_spreading", "psd_peak_wavelength_mm_transverse"})
    EXPECT_TRUE(m.contains(key)) << key;
  // The depth TIFF matches the chord map pixel by pixel (float32).
  const auto measured = read_tiff(out / "effective_depth.tif");
  const auto expected = read_tiff(images / "effective_depth_true.tif");
  ASSERT_EQ(measured.at(0).size(), expected.at(0).size());
  for (std::size_t i = 0; i < measured[0].size(); ++i)
    ASSERT_NEAR(measured[0].values[i], expected[0].values[i], 1e-3) << i;
  for (const char* file :
       {"effective_depth.png", "transmission.png", "depth_cdf.csv", "depth_psd.csv"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
}

TEST_F(XrayCli, SixteenBitNoisyImagesStayCloseAndReportTheirClamps) {
  const auto m = simulate_and_analyze(
      "--energy-kev 30", "--dark-counts 500 --photon-noise --read-noise-counts 5 --seed 3");
  // The bare fifth of the pixels, noisy around T = 1, clamps about half of its pixels to depth 0
  // and keeps the other half: the mean rises by about 0.2 * sigma / sqrt(2 pi) ~ 0.4 um.
  const double truth = true_mean_depth_um();
  EXPECT_GT(m["effective_depth_mean_um"].get<double>(), truth);
  EXPECT_LT(m["effective_depth_mean_um"].get<double>(), truth + 1.0);
  EXPECT_GT(m["transmission_above_one_pixels"].get<int>(), 4000);
  EXPECT_NE(stderr_text().find("were clamped"), std::string::npos) << stderr_text();
}

TEST_F(XrayCli, CalibrationCurveInsteadOfAnEnergy) {
  // A monochromatic curve at mu = 2 / mm (T = exp(-h mu)): the lattice depth is recovered.
  const fs::path curve = write(
      "curve.csv", "transmission,effective_depth_um\n" + std::to_string(std::exp(-0.1)) + ",50\n");
  const auto m = simulate_and_analyze("--calibration " + curve.string(), "--format float32");
  EXPECT_EQ(m["depth_conversion"], "calibration");
  EXPECT_NEAR(m["effective_depth_mean_um"].get<double>(), true_mean_depth_um(), 1e-3);
}

TEST_F(XrayCli, APolychromaticBeamAnalyzesBackToItsChordMap) {
  // The study's tube through its build plate: simulate and analyze share the hardened curve.
  const auto m = simulate_and_analyze("--tube-kv 50 --filter al:2", "--format float32");
  EXPECT_EQ(m["depth_conversion"], "polychromatic");
  EXPECT_NEAR(m["effective_depth_mean_um"].get<double>(), true_mean_depth_um(), 1e-4);
  EXPECT_EQ(m["filters"][0]["material"], "al");
  EXPECT_EQ(m["detector_weighting"], "photon-counting");
  EXPECT_GT(m["effective_attenuation_per_mm_at_1_um"].get<double>(),
            m["effective_attenuation_per_mm_at_100_um"].get<double>());
  // The same images read as monochromatic at the detected mean energy come out too thin or too
  // thick, not the same: the hardening matters at these depths.
  EXPECT_EQ(run("xray analyze --powder " + (dir_ / "images" / "powder.tif").string() + " --bare " +
                (dir_ / "images" / "bare.tif").string() + " --dark " +
                (dir_ / "images" / "dark.tif").string() + " --pixel-um 2.5 --energy-kev " +
                std::to_string(m["detected_mean_energy_kev"].get<double>()) +
                " --nominal-thickness-um 25 --no-plots --out " + (dir_ / "mono").string()),
            0)
      << stderr_text();
  const double mono = json(dir_ / "mono" / "xray.json")["effective_depth_mean_um"].get<double>();
  EXPECT_GT(std::abs(mono - true_mean_depth_um()), 0.01 * true_mean_depth_um()) << mono;
}

TEST_F(XrayCli, AOneLineSpectrumIsTheMonochromaticBeam) {
  const fs::path line = write("line.csv", "energy_kev,relative_photons\n30,1\n");
  const auto m =
      simulate_and_analyze("--spectrum " + line.string(), "--format float32", "--energy-kev 30");
  EXPECT_NEAR(m["effective_depth_mean_um"].get<double>(), true_mean_depth_um(), 1e-4);
  EXPECT_EQ(run("xray simulate " + write_lattice().string() + " --window-mm 0,1,0,0.5 --pixel-um " +
                "2.5 --energy-kev 30 --filter al:2 --out " + (dir_ / "bad").string()),
            1);
  EXPECT_NE(stderr_text().find("give --spectrum or --tube-kv"), std::string::npos) << stderr_text();
  EXPECT_EQ(run("xray simulate " + write_lattice().string() + " --window-mm 0,1,0,0.5 --pixel-um " +
                "2.5 --tube-kv 80 --out " + (dir_ / "bad").string()),
            1);
  EXPECT_NE(stderr_text().find("reaches 60 keV"), std::string::npos) << stderr_text();
  const fs::path soft = write("soft.csv", "energy_kev,relative_photons\n5,1\n30,1\n");
  EXPECT_EQ(run("xray simulate " + write_lattice().string() + " --window-mm 0,1,0,0.5 --pixel-um " +
                "2.5 --spectrum " + soft.string() + " --out " + (dir_ / "bad").string()),
            1);
  EXPECT_NE(stderr_text().find(soft.string() + ": photons at 5 keV"), std::string::npos)
      << stderr_text();
  EXPECT_FALSE(fs::exists(dir_ / "bad"));
}

TEST_F(XrayCli, WritesThePlotsFromXrayJson) {
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed";
  write_tiff(dir_ / "powder.tif", {Image(64, 32, 8000.0)}, {TiffSampleFormat::uint16, 10e-6});
  write_tiff(dir_ / "bare.tif", {Image(64, 32, 10000.0)}, {TiffSampleFormat::uint16, 10e-6});
  ASSERT_EQ(run("xray analyze --powder " + (dir_ / "powder.tif").string() + " --bare " +
                (dir_ / "bare.tif").string() + " --energy-kev 40 --nominal-thickness-um 110"),
            0)
      << stderr_text();
  EXPECT_TRUE(fs::exists(dir_ / "xray" / "layer_plots.png")) << stderr_text();
}

// A 5 um image analysed as 10 um gives wavelengths twice too long: the size comes from the
// TIFF, --pixel-um replaces it (saying so), and with neither the analysis refuses to guess.
TEST_F(XrayCli, ThePixelSizeComesFromTheTiffUnlessGiven) {
  write_tiff(dir_ / "powder.tif", {Image(64, 32, 8000.0)}, {TiffSampleFormat::uint16, 5e-6});
  write_tiff(dir_ / "bare.tif", {Image(64, 32, 10000.0)}, {TiffSampleFormat::uint16, 5e-6});
  const std::string images = "xray analyze --powder " + (dir_ / "powder.tif").string() +
                             " --bare " + (dir_ / "bare.tif").string() +
                             " --energy-kev 40 --nominal-thickness-um 110 --no-plots";
  ASSERT_EQ(run(images + " --out " + (dir_ / "own").string()), 0) << stderr_text();
  EXPECT_NEAR(json(dir_ / "own" / "xray.json")["pixel_um"].get<double>(), 5.0, 1e-6);
  ASSERT_EQ(run(images + " --pixel-um 2.5 --out " + (dir_ / "given").string()), 0) << stderr_text();
  EXPECT_NEAR(json(dir_ / "given" / "xray.json")["pixel_um"].get<double>(), 2.5, 1e-12);
  EXPECT_NE(stderr_text().find("--pixel-um 2.5 replaces the 5 um"), std::string::npos)
      << stderr_text();
  write_tiff(dir_ / "plain.tif", {Image(64, 32, 8000.0)}, {TiffSampleFormat::uint16});
  EXPECT_EQ(run("xray analyze --powder " + (dir_ / "plain.tif").string() + " --bare " +
                (dir_ / "bare.tif").string() +
                " --energy-kev 40 --nominal-thickness-um 110 --no-plots --out " +
                (dir_ / "none").string()),
            1);
  EXPECT_NE(stderr_text().find("plain.tif gives no pixel size"), std::string::npos)
      << stderr_text();
  EXPECT_FALSE(fs::exists(dir_ / "none"));
}

TEST_F(XrayCli, BadImagesFailWithTheFileNamedAndNoFolder) {
  write_tiff(dir_ / "powder.tif", {Image(64, 64, 5000.0)}, {TiffSampleFormat::uint16});
  write_tiff(dir_ / "bare.tif", {Image(64, 63, 9000.0)}, {TiffSampleFormat::uint16});
  test::write_cut_tiff(dir_ / "cut.tif", 64, 64, 1000);
  const fs::path out = dir_ / "out";
  const auto analyze = [&](const std::string& powder, const std::string& bare,
                           const std::string& more) {
    return run("xray analyze --powder " + (dir_ / powder).string() + " --bare " +
               (dir_ / bare).string() +
               " --nominal-thickness-um 110 --pixel-um 10 --no-plots --out " + out.string() + more);
  };
  EXPECT_NE(analyze("powder.tif", "bare.tif", " --energy-kev 30"), 0);
  EXPECT_NE(stderr_text().find("bare.tif: image is 64 x 63 pixels"), std::string::npos)
      << stderr_text();
  EXPECT_NE(analyze("cut.tif", "powder.tif", " --energy-kev 30"), 0);
  EXPECT_NE(stderr_text().find("cut.tif: page 1: cannot read row 0"), std::string::npos)
      << stderr_text();
  EXPECT_NE(analyze("powder.tif", "powder.tif", ""), 0);
  EXPECT_NE(stderr_text().find("give --energy-kev"), std::string::npos) << stderr_text();
  EXPECT_NE(analyze("powder.tif", "powder.tif", " --energy-kev 30 --roi 0,0,65,10"), 0);
  EXPECT_NE(stderr_text().find("outside the 64 x 64 image"), std::string::npos) << stderr_text();
  EXPECT_EQ(analyze("powder.tif", "powder.tif", " --energy-kev 30 --roi 0,-1,60,10"), 2);
  EXPECT_NE(stderr_text().find("--roi"), std::string::npos) << stderr_text();
  EXPECT_EQ(stderr_text().find("18446744073709551615"), std::string::npos) << stderr_text();
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(XrayCli, FitWavelengthPrintsTheConstant) {
  // As a study's summary.csv: rows of other kinematics have no frequency or amplitude, and are
  // skipped.
  const fs::path runs = write("runs.csv",
                              "case,frequency_hz,amplitude_um,wavelength_mm\ncase_0000,,,2.5\n"
                              "case_0001,1,1,1\ncase_0002,1,0.5,3\ncase_0003,,,\n");
  ASSERT_EQ(run("xray fit-wavelength " + runs.string()), 0) << stderr_text();
  const std::string text = stdout_text();
  for (const char* line :
       {"runs: 2\n", "c_f_mm_um_per_s: 1.4\n", "c_f_std_error_mm_um_per_s: 0.2\n",
        "c_f_m2_per_s: 1.4e-09\n", "r_squared: 0.9\n"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  EXPECT_EQ(text.find("by traverse velocity"), std::string::npos) << text;
}

TEST_F(XrayCli, FitWavelengthFitsEachTraverseVelocityToo) {
  // C_f = 2 at 25 mm/s and 4 at 50 mm/s (lambda = C_f / (f A) exactly); one run at 100 mm/s
  // alone is no fit of its own.
  const fs::path runs = write("runs.csv",
                              "frequency_hz,amplitude_um,traverse_velocity_mm_s,wavelength_mm\n"
                              "1,1,25,2\n2,1,25,1\n1,1,50,4\n1,2,50,2\n1,1,100,9\n");
  ASSERT_EQ(run("xray fit-wavelength " + runs.string()), 0) << stderr_text();
  const std::string text = stdout_text();
  for (const char* line :
       {"runs: 5\n",
        "traverse_velocity_mm_s: 25, runs: 2, c_f_mm_um_per_s: 2, c_f_std_error_mm_um_per_s: 0,",
        "traverse_velocity_mm_s: 50, runs: 2, c_f_mm_um_per_s: 4, c_f_std_error_mm_um_per_s: 0,"})
    EXPECT_NE(text.find(line), std::string::npos) << line << " in\n" << text;
  EXPECT_EQ(text.find("traverse_velocity_mm_s: 100"), std::string::npos) << text;
}

}  // namespace
}  // namespace spreadsim::xray
