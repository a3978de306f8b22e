#include "geometry/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"

namespace spreadsim::geometry {

TriangleMesh make_roller(double diameter, int segments, double y_begin, double y_end) {
  if (!(diameter > 0.0) || segments < 3 || !(y_end > y_begin))
    throw Error("roller needs a positive diameter, at least 3 segments and y_end > y_begin");
  TriangleMesh mesh;
  mesh.name = "roller";
  const double r = 0.5 * diameter;
  for (int k = 0; k < segments; ++k) {
    const double phi = 2.0 * std::numbers::pi * k / segments;
    mesh.vertices.push_back({r * std::cos(phi), y_begin, r * std::sin(phi)});
    mesh.vertices.push_back({r * std::cos(phi), y_end, r * std::sin(phi)});
  }
  for (int k = 0; k < segments; ++k) {
    const auto a0 = static_cast<std::uint32_t>(2 * k), a1 = a0 + 1;
    const auto b0 = static_cast<std::uint32_t>(2 * ((k + 1) % segments)), b1 = b0 + 1;
    // Going round from +x towards +z is clockwise seen along +y: (a0, a1, b0) points outwards.
    mesh.triangles.push_back({a0, a1, b0});
    mesh.triangles.push_back({b0, a1, b1});
  }
  return mesh;
}

TriangleMesh make_rectangle(const Vec3& corner, const Vec3& edge_a, const Vec3& edge_b) {
  if (norm(cross(edge_a, edge_b)) == 0.0) throw Error("rectangle edges must not be parallel");
  TriangleMesh mesh;
  mesh.name = "rectangle";
  mesh.vertices = {corner, corner + edge_a, corner + edge_a + edge_b, corner + edge_b};
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  return mesh;
}

TriangleMesh make_blade(double thickness, double height, double y_begin, double y_end) {
  if (!(thickness > 0.0) || !(height > 0.0) || !(y_end > y_begin))
    throw Error("blade needs positive thickness and height and y_end > y_begin");
  const double w = y_end - y_begin;
  const Vec3 o{0.0, y_begin, 0.0};
  const Vec3 ex{-thickness, 0, 0}, ey{0, w, 0}, ez{0, 0, height};
  TriangleMesh blade;
  blade.name = "blade";
  blade.append(make_rectangle(o, ey, ez));       // front face, normal +x
  blade.append(make_rectangle(o + ex, ez, ey));  // back face, normal -x
  blade.append(make_rectangle(o, ex, ey));       // bottom edge face, normal -z
  blade.append(make_rectangle(o + ez, ey, ex));  // top, normal +z
  blade.append(make_rectangle(o, ez, ex));       // side at y_begin, normal -y
  blade.append(make_rectangle(o + ey, ex, ez));  // side at y_end, normal +y
  return blade;
}

TriangleMesh plane_in_box(const Vec3& point, const Vec3& normal, const Box3& box) {
  TriangleMesh mesh;
  mesh.name = "plane";
  const auto corner = [&](int k) {
    return Vec3{(k & 1) ? box.max.x : box.min.x, (k & 2) ? box.max.y : box.min.y,
                (k & 4) ? box.max.z : box.min.z};
  };
  const auto height = [&](const Vec3& p) { return dot(p - point, normal); };
  const double size = norm(box.max - box.min);
  const auto add_unique = [&](const Vec3& p) {
    for (const Vec3& q : mesh.vertices)
      if (norm(p - q) <= 1e-12 * size) return;
    mesh.vertices.push_back(p);
  };
  // The box's 12 edges join corners that differ in one bit.
  for (int a = 0; a < 8; ++a)
    for (int bit : {1, 2, 4}) {
      if (a & bit) continue;
      const Vec3 p = corner(a), q = corner(a | bit);
      const double hp = height(p), hq = height(q);
      if (hp == 0.0) add_unique(p);
      if (hq == 0.0) add_unique(q);
      if ((hp < 0.0 && hq > 0.0) || (hp > 0.0 && hq < 0.0))
        add_unique(p + (hp / (hp - hq)) * (q - p));
    }
  if (mesh.vertices.size() < 3) return TriangleMesh{"plane", {}, {}};
  // Counter-clockwise about the normal, then a fan from the first corner.
  Vec3 centre{};
  for (const Vec3& v : mesh.vertices)
    centre += (1.0 / static_cast<double>(mesh.vertices.size())) * v;
  const Vec3 u = mesh.vertices[0] - centre, w = cross(normal, u);
  std::sort(mesh.vertices.begin(), mesh.vertices.end(), [&](const Vec3& l, const Vec3& r) {
    return std::atan2(dot(l - centre, w), dot(l - centre, u)) <
           std::atan2(dot(r - centre, w), dot(r - centre, u));
  });
  for (std::uint32_t k = 1; k + 1 < mesh.vertices.size(); ++k)
    mesh.triangles.push_back({0, k, k + 1});
  return mesh;
}

}  // namespace spreadsim::geometry
