// The defect-wavelength fit lambda = C_f / (f A) across runs, on exact and on scattered data.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scratch_folder.hpp"
#include "xray/wavelength_fit.hpp"

namespace spreadsim::xray {
namespace {

class XrayWavelengthFit : public test::ScratchFolderTest {};

TEST_F(XrayWavelengthFit, RecoversTheConstantOfExactRuns) {
  // C_f = 3927 mm um / s (2 pi v^2 with v = 25 mm/s, as mm^2/s^2 read in these units).
  std::vector<WavelengthRun> runs;
  for (const auto& [f, a] : {std::pair{250.0, 40.0}, {800.0, 20.0}, {1050.0, 18.0}, {1250.0, 20.0}})
    runs.push_back({f, a, 3927.0 / (f * a), std::nullopt});
  const auto fit = fit_wavelength(runs);
  EXPECT_EQ(fit.runs, 4u);
  EXPECT_NEAR(fit.c_f_mm_um_per_s, 3927.0, 1e-9);
  EXPECT_NEAR(fit.c_f_std_error_mm_um_per_s, 0.0, 1e-9);
  EXPECT_NEAR(fit.r_squared, 1.0, 1e-12);
}

TEST_F(XrayWavelengthFit, ScatteredRunsGiveTheTextbookAnswer) {
  // x = 1/(f A) = 1 and 2, lambda = 1 and 3: C = 7/5, residuals -0.4 and 0.2, SS_res = 0.2,
  // standard error sqrt(0.2 / 1 / 5) = 0.2, SS_tot = 2, R^2 = 0.9.
  const auto runs = read_wavelength_runs(
      write("runs.csv", "run,frequency_hz,amplitude_um,wavelength_mm\na,1,1,1\nb,1,0.5,3\n"));
  const auto fit = fit_wavelength(runs);
  EXPECT_NEAR(fit.c_f_mm_um_per_s, 1.4, 1e-12);
  EXPECT_NEAR(fit.c_f_std_error_mm_um_per_s, 0.2, 1e-12);
  EXPECT_NEAR(fit.r_squared, 0.9, 1e-12);
}

TEST_F(XrayWavelengthFit, BadRunsAreErrors) {
  const auto zero =
      write("zero.csv", "frequency_hz,amplitude_um,wavelength_mm\n0,10,1\n100,10,1\n");
  EXPECT_THROW(read_wavelength_runs(zero), Error);
  const auto missing = write("missing.csv", "frequency_hz,wavelength_mm\n100,1\n");
  try {
    read_wavelength_runs(missing);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("missing column 'amplitude_um'"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(fit_wavelength({{100.0, 10.0, 1.0, std::nullopt}}), Error);
}

}  // namespace
}  // namespace spreadsim::xray
