#pragma once
// Forward FFTs of real data through FFTW3. FFTW's planner (creating and destroying plans) is not
// thread-safe while executing a plan is: every plan in spreadsim is made here, under one lock.
#include <complex>
#include <cstddef>
#include <vector>

namespace spreadsim::analysis {

// n real samples -> n/2 + 1 complex bins (unnormalised, FFTW's sign convention).
std::vector<std::complex<double>> real_fft(std::vector<double> samples);
// A real ny x nx row-major field -> ny rows of nx/2 + 1 bins.
std::vector<std::complex<double>> real_fft_2d(std::vector<double> field, std::size_t nx,
                                              std::size_t ny);

}  // namespace spreadsim::analysis
