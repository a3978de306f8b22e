// `spreadsim analyze` end to end on a known packing: the numbers in layer.json and every file.
#include <gtest/gtest.h>

#include "cli_fixture.hpp"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

class AnalyzeCli : public spreadsim::test::CliTest {};

TEST_F(AnalyzeCli, WritesLayerJsonTablesAndPicturesForALattice) {
  const fs::path state = write_lattice();
  const fs::path out = dir_ / "analysis";
  ASSERT_EQ(
      run("analyze " + state.string() +
          " --window-mm 0,1,0,0.5 --voxel-um 0.5 --pixel-um 2.5 --no-plots --out " + out.string()),
      0);
  const auto m = nlohmann::json::parse(std::ifstream(out / "layer.json"));
  EXPECT_NEAR(m["packing_fraction_mean"].get<double>(), std::numbers::pi / 6, 3e-3);
  EXPECT_LT(m["packing_fraction_std"].get<double>(), 1e-6);
  EXPECT_NEAR(m["mean_layer_height_um"].get<double>(), 25.0, 1e-6);
  EXPECT_NEAR(m["effective_depth_mean_um"].get<double>(), 25.0 * std::numbers::pi / 6, 0.15);
  EXPECT_GT(m["coverage"].get<double>(), 0.5);
  EXPECT_EQ(m["bins"][0], 10);
  for (const char* file :
       {"packing_field.csv", "effective_depth.csv", "depth_cdf.csv", "depth_psd.csv",
        "layer_top.png", "packing_field.png", "effective_depth.png"})
    EXPECT_TRUE(fs::exists(out / file)) << file;
}

TEST_F(AnalyzeCli, BadWindowFailsWithoutWritingAFolder) {
  const fs::path state = write_lattice();
  const fs::path out = dir_ / "analysis";
  EXPECT_NE(
      run("analyze " + state.string() + " --window-mm 1,0,0,0.5 --no-plots --out " + out.string()),
      0);
  EXPECT_FALSE(fs::exists(out));
  const std::string text = stderr_text();
  EXPECT_NE(text.find("--window-mm"), std::string::npos) << text;
}

// The lattice covers 1 x 0.5 mm; a window given in metres (1e-3 mm wide) holds no centre.
TEST_F(AnalyzeCli, AWindowWithoutParticlesIsAnErrorAndAdjustedBinsAreSaid) {
  const fs::path state = write_lattice();
  const fs::path out = dir_ / "analysis";
  EXPECT_EQ(
      run("analyze " + state.string() + " --window-mm 2,3,0,0.5 --no-plots --out " + out.string()),
      1);
  EXPECT_NE(stderr_text().find("no particle centre of " + state.string() +
                               " lies in it (the particles span x"),
            std::string::npos)
      << stderr_text();
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(run("analyze " + state.string() +
                " --window-mm 0,1,0,0.5 --bin-um 150 --no-plots --out " + out.string()),
            0)
      << stderr_text();
  EXPECT_NE(stderr_text().find("--bin-um 150 does not divide the window; bins of 142.9 x 166.7 um"),
            std::string::npos)
      << stderr_text();
  const auto m = nlohmann::json::parse(std::ifstream(out / "layer.json"));
  EXPECT_NEAR(m["bin_um_used"][0].get<double>(), 1000.0 / 7.0, 1e-9);
  EXPECT_NEAR(m["bin_um_used"][1].get<double>(), 500.0 / 3.0, 1e-9);
}

}  // namespace
