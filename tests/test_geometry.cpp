// Triangle meshes: closest points by feature, STL round trips, the segmented roller, mesh index.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>

#include "core/error.hpp"
#include "geometry/closest_point.hpp"
#include "geometry/mesh_index.hpp"
#include "geometry/rough_roller.hpp"
#include "geometry/shapes.hpp"
#include "geometry/stl.hpp"
#include "scratch_folder.hpp"

namespace spreadsim::geometry {
namespace {

const Vec3 a{0, 0, 0}, b{1, 0, 0}, c{0, 1, 0};

TEST(ClosestPoint, FaceEdgeAndVertexRegions) {
  auto q = closest_point_on_triangle({0.2, 0.2, 0.7}, a, b, c);
  EXPECT_EQ(q.feature, Feature::face);
  EXPECT_NEAR(norm(q.point - Vec3{0.2, 0.2, 0.0}), 0.0, 1e-15);
  q = closest_point_on_triangle({0.5, -1.0, 0.3}, a, b, c);
  EXPECT_EQ(q.feature, Feature::edge);
  EXPECT_EQ(q.index, 0);
  EXPECT_EQ(q.point, (Vec3{0.5, 0.0, 0.0}));
  q = closest_point_on_triangle({1.0, 1.0, 0.0}, a, b, c);
  EXPECT_EQ(q.feature, Feature::edge);
  EXPECT_EQ(q.index, 1);
  EXPECT_NEAR(q.point.x, 0.5, 1e-15);
  q = closest_point_on_triangle({-1.0, 0.5, 0.0}, a, b, c);
  EXPECT_EQ(q.feature, Feature::edge);
  EXPECT_EQ(q.index, 2);
  EXPECT_EQ(closest_point_on_triangle({-1, -1, 2}, a, b, c).feature, Feature::vertex);
  EXPECT_EQ(closest_point_on_triangle({2, -0.5, 0}, a, b, c).index, 1);
  EXPECT_EQ(closest_point_on_triangle({-0.2, 3, 0}, a, b, c).index, 2);
}

TEST(ClosestPoint, IsNeverFartherThanAnySampledPointOfTheTriangle) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.5, 1.5), w(0.0, 1.0);
  for (int n = 0; n < 200; ++n) {
    const Vec3 p{u(rng), u(rng), u(rng)};
    const double best = norm(closest_point_on_triangle(p, a, b, c).point - p);
    for (int k = 0; k < 50; ++k) {
      double s = w(rng), t = w(rng);
      if (s + t > 1) {
        s = 1 - s;
        t = 1 - t;
      }
      ASSERT_LE(best, norm(a + s * (b - a) + t * (c - a) - p) + 1e-12);
    }
  }
}

TEST(Roller, StudyRollerHasItsSegmentsAreaAndOutwardNormals) {
  const double d = 10e-3, width = 1e-3;
  const TriangleMesh roller = make_roller(d, 125, 0.0, width);
  EXPECT_EQ(roller.size(), 250u);
  const double perimeter = 125 * d * std::sin(std::numbers::pi / 125);
  EXPECT_NEAR(roller.area(), perimeter * width, 1e-12 * perimeter * width);
  for (std::size_t t = 0; t < roller.size(); ++t) {
    const Vec3 centroid =
        (1.0 / 3) * (roller.corner(t, 0) + roller.corner(t, 1) + roller.corner(t, 2));
    EXPECT_GT(dot(roller.normal(t), Vec3{centroid.x, 0, centroid.z}), 0.0) << "triangle " << t;
  }
}

TEST(Roller, SegmentedRollerStaysWithinItsSagittaOfTheCylinder) {
  const double r = 5e-3, sagitta = r * (1 - std::cos(std::numbers::pi / 125));
  const MeshIndex index(make_roller(2 * r, 125, 0.0, 1e-3), 50e-6);
  for (int k = 0; k < 720; ++k) {
    const double phi = 2 * std::numbers::pi * k / 720.0;
    const Vec3 p{(r + 20e-6) * std::cos(phi), 0.5e-3, (r + 20e-6) * std::sin(phi)};
    const auto hit = index.closest(p, 50e-6);
    ASSERT_TRUE(hit);
    const double cylinder_gap = 20e-6;
    EXPECT_GE(hit->distance, cylinder_gap - 1e-12);
    EXPECT_LE(hit->distance, cylinder_gap + sagitta + 1e-12);
  }
  EXPECT_NEAR(sagitta, 1.58e-6, 0.01e-6);
}

// The radius' deviation of each vertex of a rough roller, and where along the axis it lies.
struct Deviations {
  std::vector<double> radius_minus_nominal, y;
};
Deviations deviations_of(const TriangleMesh& roller, double nominal) {
  Deviations d;
  for (const Vec3& v : roller.vertices) {
    d.radius_minus_nominal.push_back(std::hypot(v.x, v.z) - nominal);
    d.y.push_back(v.y);
  }
  return d;
}

// The study's roughness (Ra 2.7 um) at an assumed correlation length of 250 um: the vertices'
// mean absolute deviation is Ra, its autocorrelation one correlation length around the roller
// is 1/e; the field repeats with the period along the axis; the faces point outwards; the same
// seed gives the same surface and another another.
TEST(Roller, RoughRollerHasItsRaCorrelationAndPeriod) {
  const double d = 10e-3, ra = 2.7e-6, l = 250e-6, period = 1e-3;
  const Roughness roughness{ra, l, 1};
  const TriangleMesh roller = make_rough_roller(d, 125, -0.5e-3, 1.5e-3, period, roughness);
  EXPECT_EQ(roller.size(), rough_roller_triangles(d, 125, -0.5e-3, 1.5e-3, period, l));
  const Deviations dev = deviations_of(roller, 0.5 * d);
  double mean_abs = 0.0;
  for (const double h : dev.radius_minus_nominal) mean_abs += std::abs(h);
  mean_abs /= static_cast<double>(dev.radius_minus_nominal.size());
  EXPECT_NEAR(mean_abs, ra, 0.05 * ra);
  // Around the roller: 503 vertices a quarter of l apart, so l is 4 vertices; the field's
  // correlation there is exp(-1) within the scatter of a finite sample.
  const std::size_t around = 503;
  ASSERT_EQ(roller.vertices.size() % around, 0u);
  double c0 = 0.0, c4 = 0.0;
  for (std::size_t v = 0; v < dev.radius_minus_nominal.size(); ++v) {
    const std::size_t row = v / around, next = row * around + (v % around + 4) % around;
    c0 += dev.radius_minus_nominal[v] * dev.radius_minus_nominal[v];
    c4 += dev.radius_minus_nominal[v] * dev.radius_minus_nominal[next];
  }
  EXPECT_NEAR(c4 / c0, std::exp(-1.0), 0.1);
  // A row one period further along the axis has the same radii.
  const std::size_t rows_per_period = 16;  // 1 mm / 62.5 um
  for (std::size_t v = around; v + rows_per_period * around < roller.vertices.size() - around;
       v += 37) {
    ASSERT_NEAR(dev.y[v + rows_per_period * around] - dev.y[v], period, 1e-12);
    ASSERT_EQ(dev.radius_minus_nominal[v + rows_per_period * around], dev.radius_minus_nominal[v]);
  }
  for (std::size_t t = 0; t < roller.size(); ++t) {
    const Vec3 centroid =
        (1.0 / 3) * (roller.corner(t, 0) + roller.corner(t, 1) + roller.corner(t, 2));
    ASSERT_GT(dot(roller.normal(t), Vec3{centroid.x, 0, centroid.z}), 0.0) << "triangle " << t;
  }
  EXPECT_EQ(make_rough_roller(d, 125, -0.5e-3, 1.5e-3, period, roughness).vertices,
            roller.vertices);
  EXPECT_NE(make_rough_roller(d, 125, -0.5e-3, 1.5e-3, period, {ra, l, 2}).vertices,
            roller.vertices);
}

// A step up by h at x = 0 (a raised plate edge): floor z = 0 for x < 0, riser facing -x, top
// z = h for x > 0; solid below. Its edge at the floor is concave, the one at the top convex.
TriangleMesh make_step(double h) {
  TriangleMesh step = make_rectangle({-1e-3, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  step.append(make_rectangle({0, 0, 0}, {0, 0, h}, {0, 1e-3, 0}));
  step.append(make_rectangle({0, 0, h}, {1e-3, 0, 0}, {0, 1e-3, 0}));
  return step;
}

// The index's closest point against every triangle's, for `count` points drawn by `draw`; returns
// how many lay within the query radius of the mesh.
template <typename Draw>
int expect_matches_brute_force(const TriangleMesh& mesh, double query_radius, int count,
                               Draw draw) {
  const MeshIndex index(mesh, query_radius);
  EXPECT_EQ(index.query_radius(), query_radius);
  const Box3 box = bounding_box(mesh);
  const double rounding = 1e-15 + 4e-16 * norm(box.max - box.min);  // metres: a few ulps
  std::mt19937_64 rng(8);
  int found = 0;
  for (int n = 0; n < count; ++n) {
    const Vec3 p = draw(rng);
    double brute = 1e300;
    TrianglePoint nearest;
    Vec3 outward;
    for (std::uint32_t t = 0; t < mesh.size(); ++t) {
      if (norm(mesh.normal(t)) == 0.0) continue;  // zero area: its neighbours hold its edges
      const TrianglePoint q =
          closest_point_on_triangle(p, mesh.corner(t, 0), mesh.corner(t, 1), mesh.corner(t, 2));
      if (norm(q.point - p) < brute) {
        brute = norm(q.point - p);
        nearest = q;
        outward = q.feature == Feature::face   ? index.normal(t)
                  : q.feature == Feature::edge ? index.edge_normal(t, q.index)
                                               : index.corner_normal(t, q.index);
      }
    }
    const auto hit = index.closest(p, query_radius);
    if (brute <= query_radius) {
      EXPECT_TRUE(hit) << p.x << " " << p.y << " " << p.z << " at " << brute;
      if (!hit) continue;
      EXPECT_NEAR(hit->distance, brute, rounding);
      EXPECT_NEAR(norm(hit->point - nearest.point), 0.0, rounding);
      EXPECT_EQ(hit->feature, nearest.feature);
      EXPECT_NEAR(norm(hit->outward - outward), 0.0, 1e-12);
      ++found;
    } else {
      EXPECT_FALSE(hit);
    }
  }
  return found;
}

TEST(MeshIndex, MatchesBruteForceAndRespectsTheDistanceLimit) {
  std::uniform_real_distribution<double> u(-0.5e-3, 2.5e-3);
  const auto around_the_blade = [&](std::mt19937_64& rng) {
    return Vec3{u(rng) - 1e-3, u(rng) - 0.5e-3, u(rng)};
  };
  EXPECT_GT(expect_matches_brute_force(make_blade(0.2e-3, 2e-3, 0.0, 1e-3), 0.1e-3, 2000,
                                       around_the_blade),
            50);
}

// Points within about the query radius of the study's roller, whose slanted segments, and the
// halves of each, are listed only in the cells near them.
TEST(MeshIndex, MatchesBruteForceNearTheSegmentedRoller) {
  const double r = 5e-3, query_radius = 52e-6;
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), y(-0.1e-3, 1.1e-3),
      out(-1.5 * query_radius, 1.5 * query_radius);
  const auto near_the_surface = [&](std::mt19937_64& rng) {
    const double phi = angle(rng), from_axis = r + out(rng);
    return Vec3{from_axis * std::cos(phi), y(rng), from_axis * std::sin(phi)};
  };
  EXPECT_GT(expect_matches_brute_force(make_roller(2 * r, 125, 0.0, 1e-3), query_radius, 4000,
                                       near_the_surface),
            2000);
}

// A tilted sheet too large for cells of the query radius (20 m by 10 m, 1 mm): its cells grow,
// and the index still answers every point within the query radius it was built for, over the
// sheet and past its rim, where only the edges' bound can rule a triangle out.
TEST(MeshIndex, AnswersItsQueryRadiusWhereItsCellsGrow) {
  const Vec3 corner{0, 0, 0}, along{20, 0, 6}, across{0, 10, 4};
  const TriangleMesh sheet = make_rectangle(corner, along, across);
  const double query_radius = 1e-3;
  const Vec3 normal = (1.0 / norm(cross(along, across))) * cross(along, across);
  const Vec3 outwards = (1.0 / norm(along)) * along;  // across the far rim, in the sheet's plane
  std::uniform_real_distribution<double> u(0.0, 1.0), off(-1.5 * query_radius, 1.5 * query_radius);
  int drawn = 0;
  const auto near_the_sheet_or_its_rim = [&](std::mt19937_64& rng) {
    const Vec3 on_the_sheet = corner + u(rng) * along + u(rng) * across + off(rng) * normal;
    if (++drawn % 2 == 0) return on_the_sheet;
    return corner + along + u(rng) * across + off(rng) * normal + off(rng) * outwards;
  };
  EXPECT_GT(expect_matches_brute_force(sheet, query_radius, 2000, near_the_sheet_or_its_rim), 1000);
}

// Over a step up (a raised plate edge), a point above the floor can be nearer the riser's top
// edge than the floor face it projects onto: the edge must win over the face.
TEST(MeshIndex, MatchesBruteForceWhereAnEdgeIsNearerThanAFace) {
  const double h = 50e-6;
  std::uniform_real_distribution<double> x(-0.1e-3, 0.1e-3), y(0.1e-3, 0.9e-3), z(-20e-6, 0.12e-3);
  const auto around_the_riser = [&](std::mt19937_64& rng) { return Vec3{x(rng), y(rng), z(rng)}; };
  EXPECT_GT(expect_matches_brute_force(make_step(h), 0.1e-3, 3000, around_the_riser), 2000);
}

// A zero-area triangle (an STL may hold one) is never the answer: its neighbours' are.
TEST(MeshIndex, PassesOverATriangleOfZeroArea) {
  TriangleMesh sheet = make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  const auto first = static_cast<std::uint32_t>(sheet.vertices.size());
  sheet.vertices.push_back({0.2e-3, 0.5e-3, 0});
  sheet.vertices.push_back({0.5e-3, 0.5e-3, 0});
  sheet.vertices.push_back({0.8e-3, 0.5e-3, 0});
  sheet.triangles.push_back({first, first + 1, first + 2});
  std::uniform_real_distribution<double> u(-0.1e-3, 1.1e-3), z(-0.1e-3, 0.1e-3);
  const auto around_the_sheet = [&](std::mt19937_64& rng) { return Vec3{u(rng), u(rng), z(rng)}; };
  EXPECT_GT(expect_matches_brute_force(sheet, 0.1e-3, 2000, around_the_sheet), 1000);
}

// Walks of small steps, as a particle takes between steps, each from a point `start` draws:
// closest() with a face region kept along the walk gives the same bits as without one, wherever
// the walk crosses a diagonal, an edge or a corner. Returns the share of queries the region
// answered (its anchor left where it was).
template <typename Start>
double expect_face_regions_exact(const TriangleMesh& mesh, double query_radius, double step,
                                 Start start) {
  const MeshIndex index(mesh, query_radius);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> jitter(0.0, step);
  int queries = 0, from_region = 0;
  for (int walk = 0; walk < 60; ++walk) {
    Vec3 p = start(rng);
    FaceRegion region;
    for (int n = 0; n < 400; ++n, ++queries) {
      p += Vec3{jitter(rng), jitter(rng), jitter(rng)};
      const auto kept = index.closest(p, query_radius, region);
      const auto looked_up = index.closest(p, query_radius);
      EXPECT_EQ(kept.has_value(), looked_up.has_value()) << p.x << " " << p.y << " " << p.z;
      from_region += region.radius_squared > 0.0 && !(region.anchor == p);
      if (!kept || !looked_up) continue;
      EXPECT_EQ(kept->point, looked_up->point) << p.x << " " << p.y << " " << p.z;
      EXPECT_EQ(kept->distance, looked_up->distance);
      EXPECT_EQ(kept->triangle, looked_up->triangle);
      EXPECT_EQ(kept->feature, looked_up->feature);
      EXPECT_EQ(kept->outward, looked_up->outward);
    }
  }
  return static_cast<double>(from_region) / queries;
}

TEST(MeshIndex, FaceRegionsGiveTheSameAnswerAlongWalks) {
  const double h = 50e-6, query_radius = 0.1e-3;
  std::uniform_real_distribution<double> x(-0.1e-3, 0.1e-3), y(0.1e-3, 0.9e-3), z(-10e-6, 80e-6);
  const auto over_the_step = [&](std::mt19937_64& rng) { return Vec3{x(rng), y(rng), z(rng)}; };
  EXPECT_GT(expect_face_regions_exact(make_step(h), query_radius, 2e-6, over_the_step), 0.5);
  const double r = 5e-3, roller_radius = 52e-6;
  std::uniform_real_distribution<double> angle(0.0, 2 * std::numbers::pi), along(0.1e-3, 0.9e-3),
      out(-0.2 * roller_radius, roller_radius);
  const auto near_the_roller = [&](std::mt19937_64& rng) {
    const double phi = angle(rng), from_axis = r + out(rng);
    return Vec3{from_axis * std::cos(phi), along(rng), from_axis * std::sin(phi)};
  };
  EXPECT_GT(expect_face_regions_exact(make_roller(2 * r, 125, 0.0, 1e-3), roller_radius, 1e-6,
                                      near_the_roller),
            0.5);
}

// Whether p is behind the surface by the sign of the pseudo-normal at its closest point, for
// random points within the query radius; `inside` is the solid's own test.
template <typename Inside>
int expect_sides_right(const TriangleMesh& mesh, const Vec3& lo, const Vec3& hi, Inside inside) {
  const MeshIndex index(mesh, 0.1e-3);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  int near_edges = 0;
  for (int n = 0; n < 4000; ++n) {
    const Vec3 p{lo.x + u(rng) * (hi.x - lo.x), lo.y + u(rng) * (hi.y - lo.y),
                 lo.z + u(rng) * (hi.z - lo.z)};
    const auto hit = index.closest(p, 0.1e-3);
    if (!hit || hit->distance < 1e-12) continue;
    EXPECT_EQ(dot(p - hit->point, hit->outward) < 0.0, inside(p))
        << p.x << " " << p.y << " " << p.z;
    near_edges += hit->feature != Feature::face;
  }
  return near_edges;
}

TEST(PseudoNormals, TellInsideFromOutsideAtConcaveAndConvexEdges) {
  const double h = 0.1e-3;
  const auto solid = [&](const Vec3& p) { return p.x < 0.0 ? p.z < 0.0 : p.z < h; };
  EXPECT_GT(
      expect_sides_right(make_step(h), {-0.3e-3, 0.2e-3, -0.2e-3}, {0.3e-3, 0.8e-3, 0.3e-3}, solid),
      150);
  // Just below the concave edge, in the solid: its closest point is the edge itself, where
  // neither face's normal alone says "behind".
  const MeshIndex index(make_step(h), 0.1e-3);
  const auto hit = index.closest({1e-6, 0.5e-3, -1e-6}, 0.1e-3);
  ASSERT_TRUE(hit);
  EXPECT_EQ(hit->feature, Feature::edge);
  EXPECT_NEAR(hit->outward.x, -std::sqrt(0.5), 1e-12);
  EXPECT_NEAR(hit->outward.z, std::sqrt(0.5), 1e-12);
}

TEST(PseudoNormals, NothingIsBehindTheRimOfAnOpenSheet) {
  // A floor of 1 x 1 mm: behind it only where the point lies over the floor itself; beyond its
  // rim edges and corners, below the plane or not, a point is outside.
  const auto behind = [](const Vec3& p) {
    return p.z < 0.0 && p.x > 0.0 && p.x < 1e-3 && p.y > 0.0 && p.y < 1e-3;
  };
  EXPECT_GT(expect_sides_right(make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0}),
                               {0.8e-3, -0.1e-3, -0.1e-3}, {1.1e-3, 0.5e-3, 0.1e-3}, behind),
            500);
}

TEST(PseudoNormals, TellInsideFromOutsideAroundAClosedBoxOfSeparateFaces) {
  // The blade is six rectangles appended without shared corners: welding by position joins them.
  const double t = 0.2e-3, h = 0.5e-3;
  const auto solid = [&](const Vec3& p) {
    return p.x > -t && p.x < 0.0 && p.y > 0.0 && p.y < 1e-3 && p.z > 0.0 && p.z < h;
  };
  EXPECT_GT(expect_sides_right(make_blade(t, h, 0.0, 1e-3), {-0.35e-3, -0.1e-3, -0.1e-3},
                               {0.1e-3, 1.1e-3, 0.6e-3}, solid),
            500);
}

class Stl : public test::ScratchFolderTest {};

TEST_F(Stl, AsciiAndBinaryRoundTripsKeepTrianglesAndShareVertices) {
  const TriangleMesh roller = make_roller(10e-3, 125, 0.0, 1e-3);
  write_stl_ascii(dir_ / "roller_ascii.stl", roller);
  write_stl_binary(dir_ / "roller_binary.stl", roller);
  for (const char* name : {"roller_ascii.stl", "roller_binary.stl"}) {
    const TriangleMesh back = read_stl(dir_ / name);
    ASSERT_EQ(back.size(), roller.size()) << name;
    EXPECT_EQ(back.vertices.size(), roller.vertices.size()) << name << ": corners must be merged";
    for (std::size_t t = 0; t < roller.size(); ++t)
      for (int k = 0; k < 3; ++k)
        ASSERT_NEAR(norm(back.corner(t, k) - roller.corner(t, k)), 0.0, 1e-9) << name;
  }
  const TriangleMesh mm = read_stl(dir_ / "roller_ascii.stl", 1e3);  // scaled on reading
  EXPECT_NEAR(bounding_box(mm).max.x, 5.0, 1e-6);
}

TEST_F(Stl, BrokenFilesFailWithTheirName) {
  const auto truncated = write("truncated.stl",
                               "solid x\n facet normal 0 0 1\n outer loop\n vertex 0 0 0\n vertex "
                               "1 0 0\n endloop\n endfacet\n");
  try {
    read_stl(truncated);
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("truncated.stl:7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_stl(write("junk.stl", std::string(200, 'x'))), Error);
  EXPECT_THROW(read_stl(dir_ / "absent.stl"), Error);
}

std::string error_of_stl(const std::filesystem::path& file) {
  try {
    read_stl(file);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

// A binary STL whose 80-byte header begins with "solid", as some exporters write it.
std::string binary_with_solid_header(const TriangleMesh& mesh,
                                     const std::filesystem::path& scratch) {
  write_stl_binary(scratch, mesh);
  std::ifstream in(scratch, std::ios::binary);
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  bytes.replace(0, 12, "solid export");
  return bytes;
}

TEST_F(Stl, TruncatedBinaryWithASolidHeaderIsNamedAsBinary) {
  const TriangleMesh plate = make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  const std::string bytes = binary_with_solid_header(plate, dir_ / "scratch.stl");
  EXPECT_EQ(read_stl(write("whole.stl", bytes)).size(),
            plate.size());  // the header alone is no reason to refuse
  const std::string message = error_of_stl(write("cut.stl", bytes.substr(0, bytes.size() - 7)));
  EXPECT_NE(message.find("binary STL of 2 triangles should have 184 bytes but has 177"),
            std::string::npos)
      << message;
}

TEST_F(Stl, MeshesThatCannotBeAToolAreRefused) {
  EXPECT_NE(error_of_stl(write("empty.stl", std::string(80, ' ') + std::string(4, '\0')))
                .find("no triangles"),
            std::string::npos);
  const std::string point =
      "solid p\nfacet normal 0 0 1\nouter loop\nvertex 1 1 1\nvertex 1 1 1\nvertex 1 1 1\n"
      "endloop\nendfacet\nendsolid p\n";
  EXPECT_NE(error_of_stl(write("point.stl", point)).find("zero area"), std::string::npos);
  TriangleMesh poisoned = make_rectangle({0, 0, 0}, {1e-3, 0, 0}, {0, 1e-3, 0});
  poisoned.vertices[1].y = std::numeric_limits<double>::infinity();
  write_stl_binary(dir_ / "inf.stl", poisoned);
  EXPECT_NE(error_of_stl(dir_ / "inf.stl").find("has a coordinate that is not finite"),
            std::string::npos)
      << error_of_stl(dir_ / "inf.stl");
}

}  // namespace
}  // namespace spreadsim::geometry
