// ParaView frames: the arrays a frame holds read back as written (binary, compressed), the
// contact counts, the walls of explicit runs as polygons, and corrupt files refused.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include "core/config.hpp"
#include "core/error.hpp"
#include "geometry/shapes.hpp"
#include "io/particle_state.hpp"
#include "io/vtk_writer.hpp"
#include "io/vtk_xml.hpp"
#include "process/explicit_scenario.hpp"
#include "process/run_scenario.hpp"
#include "scratch_folder.hpp"
#include "spreadsim/build_info.hpp"
#include "test_support.hpp"

namespace spreadsim {
namespace {

class VtkFrames : public test::ScratchFolderTest {};

constexpr double radius = 15e-6;

// A chain of five particles, each overlapping the next, lying on a floor they all press into,
// and one particle alone above: contacts 2, 3, 3, 3, 2 and 0.
dem::Simulation chain_on_a_floor() {
  const dem::Material m = test::plain_material(0.5);
  dem::ParticleStore p;
  for (int k = 0; k < 5; ++k)
    p.add(10 + k, {0.2e-3 + k * 1.9 * radius, 0.5e-3, 0.95 * radius}, radius, 4430.0,
          {0.01 * k, 0, 0});
  p.add(99, {0.7e-3, 0.5e-3, 0.5e-3}, 0.5 * radius, 4430.0, {0, 0, -0.2}, {0, 30.0, 0});
  return dem::Simulation(test::box_settings(m, 1e-3, false), std::move(p),
                         {{{0, 0, 0}, {0, 0, 1}, {}, 0.0, 1.0}});
}

TEST_F(VtkFrames, ParticleFrameHoldsEveryArrayAsWrittenAndOneVertexCellPerParticle) {
  const dem::Simulation sim = chain_on_a_floor();
  const auto contacts = sim.contact_counts();
  ASSERT_EQ(contacts, (std::vector<std::uint16_t>{2, 3, 3, 3, 2, 0}));
  io::write_vtp(dir_ / "frame.vtp", sim.particles(), contacts);

  const io::VtkXmlFile frame(dir_ / "frame.vtp");
  const dem::ParticleStore& p = sim.particles();
  const auto close = [](double written, double read) {
    return std::abs(written - read) <= 1e-7 * std::abs(written) + 1e-30;
  };
  const auto expect_vectors = [&](const char* name, const std::vector<Vec3>& written) {
    const io::VtkValues read = frame.array(name);
    ASSERT_EQ(read.components, 3) << name;
    ASSERT_EQ(read.values.size(), 3 * written.size()) << name;
    for (std::size_t i = 0; i < written.size(); ++i)
      for (int a = 0; a < 3; ++a)
        EXPECT_TRUE(close(written[i][a], read.values[3 * i + a])) << name << " " << i;
  };
  expect_vectors("position", p.position);
  expect_vectors("velocity", p.velocity);
  expect_vectors("angular_velocity", p.angular_velocity);
  expect_vectors("force", p.force);
  const auto ids = frame.array("id").values, radii = frame.array("radius").values,
             touching = frame.array("contacts").values;
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(ids[i], static_cast<double>(p.id[i]));
    EXPECT_TRUE(close(p.radius[i], radii[i]));
    EXPECT_EQ(touching[i], contacts[i]);
  }
  EXPECT_GT(std::abs(p.force[2].z), 0.0);  // the floor pushes: force is not all zero
  const auto connectivity = frame.array("connectivity").values,
             offsets = frame.array("offsets").values;
  ASSERT_EQ(connectivity.size(), p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    EXPECT_EQ(connectivity[i], static_cast<double>(i));
    EXPECT_EQ(offsets[i], static_cast<double>(i + 1));
  }
  // analyze reads the frame back as the spheres it shows.
  const auto spheres = io::read_spheres(dir_ / "frame.vtp");
  ASSERT_EQ(spheres.size(), p.size());
  EXPECT_TRUE(close(spheres[5].radius, 0.5 * radius));
}

TEST_F(VtkFrames, SeriesListsEachPartInItsOwnCollection) {
  const dem::Simulation sim = chain_on_a_floor();
  geometry::TriangleMesh floor =
      geometry::plane_in_box({0, 0, 0}, {0, 0, 1}, {{0, 0, 0}, {1e-3, 1e-3, 1e-3}});
  floor.name = "wall_0";
  io::FrameSeries series(dir_);
  for (double t : {0.0, 1e-3}) series.write(sim.particles(), sim.contact_counts(), t, {&floor, 1});
  series.finish();
  for (const char* name : {"particles", "wall_0"}) {
    std::ifstream in(dir_ / (std::string(name) + ".pvd"));
    const std::string pvd((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    for (const char* frame : {"_000000.vtp", "_000001.vtp"})
      EXPECT_NE(pvd.find("frames/" + std::string(name) + frame), std::string::npos)
          << name << frame << "\n"
          << pvd;
  }
  const io::VtkXmlFile wall(dir_ / "frames" / "wall_0_000001.vtp");
  EXPECT_EQ(wall.array("position").values.size(), 12u);  // the floor's square
  EXPECT_EQ(wall.array("connectivity").values.size(), 6u);
}

TEST_F(VtkFrames, DamagedFramesAreRefusedNamingTheFileAndArray) {
  const dem::Simulation sim = chain_on_a_floor();
  io::write_vtp(dir_ / "frame.vtp", sim.particles(), sim.contact_counts());
  std::ifstream in(dir_ / "frame.vtp", std::ios::binary);
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto error_of = [&](const std::string& text) -> std::string {
    std::ofstream(dir_ / "bad.vtp", std::ios::binary) << text;
    try {
      (void)io::read_spheres(dir_ / "bad.vtp");
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  // Cut inside the appended data: the radii (written first) are still whole, the points not.
  const std::string truncated = error_of(good.substr(0, good.size() - 400));
  EXPECT_NE(truncated.find("bad.vtp: DataArray 'position'"), std::string::npos) << truncated;
  // A compressed block's bytes changed.
  std::string flipped = good;
  const std::size_t data = good.find('_', good.find("<AppendedData")) + 1;
  for (std::size_t k = data + 40; k < data + 60; ++k)
    flipped[k] = static_cast<char>(flipped[k] ^ 0x5a);
  EXPECT_NE(error_of(flipped).find("bad.vtp: DataArray 'radius'"), std::string::npos)
      << error_of(flipped);
  std::string no_radius = good;
  no_radius.replace(no_radius.find("Name=\"radius\""), 13, "Name=\"radiux\"");
  EXPECT_NE(error_of(no_radius).find("no DataArray named 'diameter'"), std::string::npos);
}

TEST_F(VtkFrames, AsciiFramesOfEarlierVersionsStillReadWithTheirDiameters) {
  const auto file = write(
      "old.vtp",
      "<VTKFile type=\"PolyData\"><PolyData><Piece NumberOfPoints=\"2\"><Points>"
      "<DataArray type=\"Float64\" Name=\"position\" NumberOfComponents=\"3\" format=\"ascii\">"
      "0 0 1e-5 2e-5 0 1e-5</DataArray></Points><PointData>"
      "<DataArray type=\"Float64\" Name=\"diameter\" format=\"ascii\">2e-5 3e-5</DataArray>"
      "</PointData></Piece></PolyData></VTKFile>\n");
  const auto spheres = io::read_spheres(file);
  ASSERT_EQ(spheres.size(), 2u);
  EXPECT_DOUBLE_EQ(spheres[1].radius, 1.5e-5);
  EXPECT_DOUBLE_EQ(spheres[1].centre.x, 2e-5);
}

TEST_F(VtkFrames, VtksOwnReaderReadsTheDropDemosFramesAsTheRunEnded) {
  if (std::system("/usr/bin/python3 -c 'import vtkmodules.vtkIOXML' >/dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-vtk9 is not installed";
  const std::filesystem::path source(build_info::source_dir);
  ConfigDocument document =
      ConfigDocument::from_file(source / "scenarios" / "drop_demo" / "drop_demo.toml");
  document.apply_override("output.frames_every_s=20e-3");  // the first and the last state
  process::run_explicit_scenario(process::read_explicit_scenario(document),
                                 {dir_ / "drop", nullptr});
  const std::string check = "/usr/bin/python3 " +
                            (source / "tests" / "vtk_reads_frames.py").string() + " " +
                            (dir_ / "drop").string();
  EXPECT_EQ(std::system(check.c_str()), 0) << check;
}

double area_of(const geometry::TriangleMesh& mesh) {
  return mesh.area();
}

TEST(PlaneInBox, IsThePolygonWhereThePlaneCutsTheBoxFacingAlongItsNormal) {
  const geometry::Box3 cube{{0, 0, 0}, {1, 1, 1}};
  const auto square = geometry::plane_in_box({0, 0, 0.25}, {0, 0, -1}, cube);
  EXPECT_EQ(square.vertices.size(), 4u);
  EXPECT_NEAR(area_of(square), 1.0, 1e-12);
  for (std::size_t t = 0; t < square.size(); ++t) EXPECT_NEAR(square.normal(t).z, -1.0, 1e-12);
  // Through the centre across the main diagonal: a regular hexagon of side sqrt(2)/2.
  const Vec3 n = (1.0 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  const auto hexagon = geometry::plane_in_box({0.5, 0.5, 0.5}, n, cube);
  EXPECT_EQ(hexagon.vertices.size(), 6u);
  EXPECT_NEAR(area_of(hexagon), 1.5 * std::sqrt(3.0) * 0.5, 1e-12);
  for (std::size_t t = 0; t < hexagon.size(); ++t)
    EXPECT_NEAR(dot(hexagon.normal(t), n), 1.0, 1e-12);
  EXPECT_NEAR(area_of(geometry::plane_in_box({0, 0, 0}, {0, 0, 1}, cube)), 1.0,
              1e-12);  // on a face
  EXPECT_EQ(geometry::plane_in_box({0, 0, 2}, {0, 0, 1}, cube).size(), 0u);
}

}  // namespace
}  // namespace spreadsim
