// spreadsim xray analyze-set end to end: a synthetic set of striped layers, three frequencies with
// two repeats each, made with `xray simulate` (photon noise, a seed per image) and analysed back:
// each set's mean spectrum peaks at its stripes' wavelength, the pooled statistics are those of
// its repeats, and `xray fit-wavelength` on the set summary recovers the C_f the stripes were made
// with; a set made from a study's layers by tools/synthetic_xray_set.py analyzes back to them.
// Then the manifest's mistakes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_fixture.hpp"
#include "spreadsim/build_info.hpp"

namespace spreadsim::xray {
namespace {

namespace fs = std::filesystem;

class XraySet : public test::CliTest {
 protected:
  // 25 um spheres on the substrate over x, y in [0, 2) mm where (x + shift) mod lambda lies in
  // the stripe's first half: stripes across the spreading direction, of period lambda.
  fs::path write_stripes(const std::string& name, double lambda, double shift) const {
    const fs::path file = dir_ / (name + ".csv");
    std::ofstream out(file);
    out << "id,x,y,z,diameter\n";
    const double d = 25e-6;
    int id = 0;
    for (int j = 0; j < 80; ++j)
      for (int i = 0; i < 80; ++i) {
        const double x = (i + 0.5) * d;
        if (std::fmod(x + shift, lambda) < 0.5 * lambda)
          out << ++id << "," << x << "," << (j + 0.5) * d << "," << 0.5 * d << "," << d << "\n";
      }
    return file;
  }
  // The images of a striped layer into `name`/ (powder, bare, dark).
  fs::path simulate(const std::string& name, double lambda, double shift, int seed,
                    const std::string& window = "0,2,0,2") const {
    const fs::path images = dir_ / name;
    EXPECT_EQ(run("xray simulate " + write_stripes(name, lambda, shift).string() + " --window-mm " +
                  window + " --pixel-um 10 --energy-kev 30 --photon-noise --seed " +
                  std::to_string(seed) + " --out " + images.string()),
              0)
        << stderr_text();
    return images;
  }
  nlohmann::json json(const fs::path& file) const {
    return nlohmann::json::parse(std::ifstream(file));
  }
};

TEST_F(XraySet, EachSetsMeanSpectrumPeaksAtItsStripesAndTheFitRecoversCf) {
  // lambda = C_f / (f A): C_f = 8700 mm um / s at A = 87 um gives 0.5, 0.25 and 1/6 mm at 200,
  // 400 and 600 Hz, on the rings of a 2 mm image (2, 4 and 6 per mm).
  const double c_f = 8700.0, amplitude = 87.0;
  std::ostringstream manifest;
  manifest << "powder,bare,dark,frequency_hz,amplitude_um,traverse_velocity_mm_s,"
              "nominal_thickness_um,repeat\n";
  int seed = 0;
  for (const double f : {200.0, 400.0, 600.0})
    for (const char* repeat : {"a", "b"}) {
      const double lambda = c_f / (f * amplitude) * 1e-3;
      const std::string name = "f" + std::to_string(static_cast<int>(f)) + repeat;
      simulate(name, lambda, repeat[0] == 'a' ? 0.0 : 0.3 * lambda, ++seed);
      manifest << name << "/powder.tif," << name << "/bare.tif," << name << "/dark.tif," << f << ","
               << amplitude << ",25,50," << repeat << "\n";
    }
  const fs::path list = write("manifest.csv", manifest.str());
  ASSERT_EQ(run("xray analyze-set " + list.string() + " --pixel-um 10 --energy-kev 30 --no-plots" +
                " --out " + (dir_ / "set").string()),
            0)
      << stderr_text();
  const auto summary = json(dir_ / "set" / "summary.json");
  ASSERT_EQ(summary["sets"].size(), 3u);
  ASSERT_EQ(summary["images"].size(), 6u);
  for (const auto& set : summary["sets"]) {
    const double f = set["frequency_hz"].get<double>();
    EXPECT_EQ(set["repeats"], 2);
    EXPECT_NEAR(set["wavelength_mm"].get<double>(), c_f / (f * amplitude), 1e-9) << f;
    EXPECT_NEAR(set["psd_peak_wavelength_mm_spreading"].get<double>(), c_f / (f * amplitude), 1e-9)
        << f;
    // Repeats of one size: pooled pixels give the repeats' mean.
    EXPECT_NEAR(set["coverage"].get<double>(), set["coverage_repeats_mean"].get<double>(), 1e-12);
    EXPECT_NEAR(set["effective_depth_mean_um"].get<double>(),
                set["effective_depth_mean_um_repeats_mean"].get<double>(), 1e-9);
    EXPECT_GT(set["coverage_repeats_std"].get<double>(), 0.0);  // the noise differs
    // The chord maps' depth (simulate.json) is about half of pi/6 x 25 um; the photon noise over
    // the bare half reads as depth (T above 1 is clamped, T below 1 is not), a bias up.
    const std::string f_name = "f" + std::to_string(static_cast<int>(f));
    const double truth =
        0.5 *
        (json(dir_ / (f_name + "a") / "simulate.json")["effective_depth_mean_um"].get<double>() +
         json(dir_ / (f_name + "b") / "simulate.json")["effective_depth_mean_um"].get<double>());
    EXPECT_GT(set["effective_depth_mean_um"].get<double>(), truth) << f;
    EXPECT_LT(set["effective_depth_mean_um"].get<double>(), 1.3 * truth) << f;
    EXPECT_NEAR(truth, 0.5 * 25.0 * M_PI / 6.0, 0.15 * truth) << f;
    EXPECT_NEAR(set["packing_fraction_mean"].get<double>(),
                set["effective_depth_mean_um"].get<double>() / 50.0, 1e-12);
    const fs::path tables = dir_ / "set" / "sets" / set["set"].get<std::string>();
    EXPECT_TRUE(fs::exists(tables / "depth_cdf.csv"));
    EXPECT_TRUE(fs::exists(tables / "depth_psd.csv"));
  }
  EXPECT_TRUE(fs::exists(dir_ / "set" / "images" / "set_01_a" / "xray.json"));
  EXPECT_TRUE(fs::exists(dir_ / "set" / "images.csv"));
  ASSERT_EQ(run("xray fit-wavelength " + (dir_ / "set" / "summary.csv").string()), 0)
      << stderr_text();
  const std::string fit = stdout_text();
  const auto at = fit.find("c_f_mm_um_per_s: ");
  ASSERT_NE(at, std::string::npos) << fit;
  EXPECT_NEAR(std::stod(fit.substr(at + 17)), c_f, 1e-6 * c_f) << fit;
  EXPECT_NE(fit.find("runs: 3"), std::string::npos) << fit;
  if (std::system("/usr/bin/python3 -c 'import matplotlib' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-matplotlib is not installed: tools/plot_xray_set.py not run";
  const fs::path script = fs::path(build_info::source_dir) / "tools" / "plot_xray_set.py";
  EXPECT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + (dir_ / "set").string() +
                         " >/dev/null")
                            .c_str()),
            0);
  EXPECT_TRUE(fs::exists(dir_ / "set" / "xray_set.png"));
  // With a study's simulated layers beside them (a summary as `spreadsim study` writes it).
  fs::create_directories(dir_ / "study");
  write("study/summary.csv",
        "case,state,frequency_hz,amplitude_um,coverage,wavelength_mm,packing_fraction_mean,"
        "effective_depth_mean_um\ncase_0000,done,,,0.7,,0.27,20\ncase_0001,done,200,87,0.88,0.5,"
        "0.37,25\ncase_0002,failed,400,87,,,,\n");
  fs::remove(dir_ / "set" / "xray_set.png");
  EXPECT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + (dir_ / "set").string() +
                         " --study " + (dir_ / "study").string() + " >/dev/null")
                            .c_str()),
            0);
  EXPECT_TRUE(fs::exists(dir_ / "set" / "xray_set.png"));
}

TEST_F(XraySet, ASyntheticSetFromAStudysLayersAnalyzesBackToThem) {
  if (std::system("/usr/bin/python3 -c 'import csv' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 is not installed: tools/synthetic_xray_set.py not run";
  // A study folder as `spreadsim study` leaves it: summary.csv and each case's final.csv.
  fs::create_directories(dir_ / "study" / "cases" / "case_0000");
  fs::create_directories(dir_ / "study" / "cases" / "case_0001");
  fs::copy(write_stripes("a", 0.5e-3, 0.0), dir_ / "study" / "cases" / "case_0000" / "final.csv");
  fs::copy(write_stripes("b", 0.25e-3, 0.0), dir_ / "study" / "cases" / "case_0001" / "final.csv");
  write("study/summary.csv",
        "case,state,frequency_hz,amplitude_um,traverse_velocity_mm_s\ncase_0000,done,200,87,25\n"
        "case_0001,done,400,87,25\ncase_0002,failed,600,87,25\n");
  const fs::path script = fs::path(build_info::source_dir) / "tools" / "synthetic_xray_set.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + script.string() + " " + (dir_ / "study").string() +
                         " --out " + (dir_ / "synthetic").string() +
                         " --window-mm 0,2,0,2 --repeats 2 --nominal-thickness-um 50 --spreadsim " +
                         SPREADSIM_BINARY + " >/dev/null")
                            .c_str()),
            0);
  ASSERT_EQ(run("xray analyze-set " + (dir_ / "synthetic" / "manifest.csv").string() +
                " --pixel-um 10 --energy-kev 30 --no-plots --out " + (dir_ / "set").string()),
            0)
      << stderr_text();
  const auto sets = json(dir_ / "set" / "summary.json")["sets"];
  ASSERT_EQ(sets.size(), 2u);
  EXPECT_EQ(sets[0]["repeats"], 2);
  EXPECT_NEAR(sets[0]["wavelength_mm"].get<double>(), 0.5, 1e-9);
  EXPECT_NEAR(sets[1]["wavelength_mm"].get<double>(), 0.25, 1e-9);
  EXPECT_EQ(sets[1]["traverse_velocity_mm_s"], 25.0);
}

TEST_F(XraySet, ManifestMistakesNameFileAndLineAndWriteNothing) {
  const fs::path images = simulate("one", 0.5e-3, 0.0, 1);
  const std::string header = "powder,bare,frequency_hz,nominal_thickness_um,repeat\n";
  const std::string row = "one/powder.tif,one/bare.tif,200,50,";
  const auto refused = [&](const std::string& text, const std::string& says) {
    const fs::path list = write("bad.csv", text);
    EXPECT_EQ(run("xray analyze-set " + list.string() + " --pixel-um 10 --energy-kev 30" +
                  " --no-plots --out " + (dir_ / "bad_set").string()),
              1)
        << text;
    EXPECT_NE(stderr_text().find(says), std::string::npos) << stderr_text();
    EXPECT_FALSE(fs::exists(dir_ / "bad_set"));
  };
  refused(header + "gone/powder.tif,one/bare.tif,200,50,a\n", "bad.csv:2: column 'powder'");
  refused(header + row + "a\n" + row + "a\n", "bad.csv:3: repeat 'a' is given twice");
  refused("powder,bare,repeat\none/powder.tif,one/bare.tif,a\n", "nominal_thickness_um");
  refused(header + row + "\n", "bad.csv:2: column 'repeat' is empty");
  refused(header + "one/powder.tif,one/bare.tif,fast,50,a\n", "'fast' is not a finite number");
  // Repeats of another image size cannot be averaged ring by ring.
  simulate("small", 0.5e-3, 0.0, 2, "0,1,0,1");
  refused(header + row + "a\nsmall/powder.tif,small/bare.tif,200,50,b\n", "cannot be averaged");
}

}  // namespace
}  // namespace spreadsim::xray
