#include "process/posed_bodies.hpp"

#include "geometry/shapes.hpp"

namespace spreadsim::process {

PosedBodies::PosedBodies(const std::vector<dem::MeshWall>& bodies, double width_m)
    : bodies_(&bodies) {
  for (const auto& body : bodies) {
    geometry::TriangleMesh mesh = std::visit(
        [&](const auto& surface) {
          if constexpr (std::is_same_v<std::decay_t<decltype(surface)>, geometry::Cylinder>)
            return geometry::make_roller(2.0 * surface.radius, 360, 0.0, width_m);
          else
            return surface->mesh();
        },
        body.surface);
    mesh.name = body.name;
    body_frame_.push_back(std::move(mesh));
  }
}

std::vector<geometry::TriangleMesh> PosedBodies::at(double time) const {
  std::vector<geometry::TriangleMesh> posed = body_frame_;
  for (std::size_t b = 0; b < posed.size(); ++b) {
    const auto& motion = (*bodies_)[b].motion;
    const motion::BodyState state = motion.at(time);
    for (auto& v : posed[b].vertices)
      v = state.position + motion::rotate(v, motion.axis, state.angle);
  }
  return posed;
}

}  // namespace spreadsim::process
