#pragma once
// The bodies of a run as triangles in the world frame at a time, for frames: meshes as they
// are, analytic cylinders tessellated finely over the periodic width.
#include <vector>

#include "dem/mesh_wall.hpp"
#include "geometry/triangle_mesh.hpp"

namespace spreadsim::process {

class PosedBodies {
 public:
  PosedBodies(const std::vector<dem::MeshWall>& bodies, double width_m);
  std::vector<geometry::TriangleMesh> at(double time) const;

 private:
  const std::vector<dem::MeshWall>* bodies_;
  std::vector<geometry::TriangleMesh> body_frame_;  // per body, in its own frame
};

}  // namespace spreadsim::process
