#include "analysis/real_fft.hpp"

#include <fftw3.h>

#include <mutex>

namespace spreadsim::analysis {
namespace {

std::mutex& planner_mutex() {
  static std::mutex m;
  return m;
}

// Plans under the lock, executes outside it, destroys under it again.
template <typename MakePlan>
void run_plan(MakePlan make_plan) {
  fftw_plan plan;
  {
    std::lock_guard lock(planner_mutex());
    plan = make_plan();
  }
  fftw_execute(plan);
  std::lock_guard lock(planner_mutex());
  fftw_destroy_plan(plan);
}

}  // namespace

std::vector<std::complex<double>> real_fft(std::vector<double> samples) {
  std::vector<std::complex<double>> out(samples.size() / 2 + 1);
  run_plan([&] {
    return fftw_plan_dft_r2c_1d(static_cast<int>(samples.size()), samples.data(),
                                reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  });
  return out;
}

std::vector<std::complex<double>> real_fft_2d(std::vector<double> field, std::size_t nx,
                                              std::size_t ny) {
  std::vector<std::complex<double>> out(ny * (nx / 2 + 1));
  run_plan([&] {
    return fftw_plan_dft_r2c_2d(static_cast<int>(ny), static_cast<int>(nx), field.data(),
                                reinterpret_cast<fftw_complex*>(out.data()), FFTW_ESTIMATE);
  });
  return out;
}

}  // namespace spreadsim::analysis
