#pragma once
// The force backends that the engine tests which must hold for any backend run on: each such
// test is written once as a typed test and instantiated here per backend (as Cabana instantiates
// one neighbour-list test body per execution space). A second backend joins `Backends`.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>

#include "dem/simulation.hpp"

namespace spreadsim::test {

using Backends = ::testing::Types<dem::CpuForceLoop>;

template <typename Backend>
std::string backend_name() {
  if constexpr (std::is_same_v<Backend, dem::CpuForceLoop>) return "Cpu";
  return "Backend";
}

// A backend with a normal contact law (dem/material.hpp), for the tests run with either law.
template <typename BackendType, dem::NormalModel Model>
struct WithLaw {
  using Backend = BackendType;
  static constexpr dem::NormalModel model = Model;
};
using BackendsWithLaws = ::testing::Types<WithLaw<dem::CpuForceLoop, dem::NormalModel::linear>,
                                          WithLaw<dem::CpuForceLoop, dem::NormalModel::hertz>>;

// Test names: the backend, and with a law its name (Cpu, CpuLinear, CpuHertz).
struct BackendNames {
  template <typename T>
  static std::string GetName(int) {
    if constexpr (requires { T::model; }) {
      std::string law(dem::to_string(T::model));
      law[0] = static_cast<char>(law[0] - 'a' + 'A');
      return backend_name<typename T::Backend>() + law;
    } else {
      return backend_name<T>();
    }
  }
};

}  // namespace spreadsim::test
