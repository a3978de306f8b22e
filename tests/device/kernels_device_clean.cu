// The kernels every backend shares, compiled for the device: every composition of the contact
// law a run can choose, the pair geometry and the Verlet step, each in a CUDA kernel. Built (not
// run: these machines have no GPU) by the ctest DeviceCleanKernels; a host-only call, a container
// or an exception in src/dem/kernels/ fails it.
#include <variant>

#include "dem/contact_law.hpp"
#include "dem/kernels/contact_law.hpp"
#include "dem/kernels/pair_geometry.hpp"
#include "dem/kernels/verlet.hpp"

namespace spreadsim::dem {
namespace {

struct PairArrays {
  const Vec3* offset;  // from i to j
  const double* radius_i;
  const double* radius_j;
  const double* root_m_star;
  const ContactMotion* motion;
  ContactHistory* history;
  ContactResult* result;
  int count;
};

template <typename Law>
__global__ void evaluate_pairs(PairArrays a, ContactParameters p, double dt) {
  const int c = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (c >= a.count) return;
  const double r_star = effective_radius(a.radius_i[c], a.radius_j[c]);
  const ContactGeometry g =
      sphere_pair_geometry(a.offset[c], a.radius_i[c], a.radius_j[c], r_star, a.root_m_star[c]);
  if (g.gap <= Law::reach(r_star, p))
    a.result[c] = Law::evaluate(g, a.motion[c], a.history[c], p, dt);
}

struct ParticleArrays {
  Vec3* position;
  Vec3* velocity;
  Vec3* angular_velocity;
  const Vec3* force;
  const Vec3* torque;
  const double* inverse_mass;
  const double* inverse_inertia;
  int count;
};

__global__ void kick_and_drift(ParticleArrays a, Vec3 gravity, double dt) {
  const int i = static_cast<int>(blockIdx.x * blockDim.x + threadIdx.x);
  if (i >= a.count) return;
  Vec3 v = a.velocity[i], w = a.angular_velocity[i];
  half_kicks(v, w, a.force[i], a.torque[i], a.inverse_mass[i], a.inverse_inertia[i], gravity,
             0.5 * dt, 2);
  a.velocity[i] = v;
  a.angular_velocity[i] = w;
  a.position[i] = drifted(a.position[i], v, dt);
}

// One kernel per alternative of AnyContactLaw: a composition added there is compiled here too.
template <typename... Laws>
constexpr int instantiate(std::variant<Laws...>*) {
  const void* kernels[] = {reinterpret_cast<const void*>(&evaluate_pairs<Laws>)...,
                           reinterpret_cast<const void*>(&kick_and_drift)};
  return static_cast<int>(sizeof kernels / sizeof kernels[0]);
}

}  // namespace

int device_kernel_count() {
  return instantiate(static_cast<AnyContactLaw*>(nullptr));
}

}  // namespace spreadsim::dem
