// Particle tables: the CSV and the whitespace benchmark formats, errors naming file:line, and a
// bit-exact write/read round trip in id order.
#include <gtest/gtest.h>
#include "scratch_folder.hpp"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.hpp"
#include "dem/particles.hpp"
#include "io/particle_table.hpp"

namespace spreadsim::io {
namespace {

namespace fs = std::filesystem;

// A fresh folder per test, removed afterwards.
class ParticleTable : public test::ScratchFolderTest {
 protected:
  // The message of the Error that reading `text` throws.
  std::string error_of(const std::string& text, fs::path* file_out = nullptr) const {
    const fs::path file = write("bad.csv", text);
    if (file_out) *file_out = file;
    try {
      read_particle_table(file);
    } catch (const Error& e) {
      return e.what();
    }
    ADD_FAILURE() << "expected an Error for:\n" << text;
    return {};
  }
};

bool mentions(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST_F(ParticleTable, CsvWithPositionsOnly) {
  const auto file = write("p.csv",
                          "id,x,y,z,diameter\n"
                          "3,1e-4,2e-4,3e-4,30e-6\n"
                          "\n"
                          "1, 0.5e-3 , 0.25e-3, 0.125e-3 ,2.5e-5\r\n");
  const auto records = read_particle_table(file);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].id, 3);  // file order is kept
  EXPECT_EQ(records[0].position, (Vec3{1e-4, 2e-4, 3e-4}));
  EXPECT_EQ(records[0].diameter, 30e-6);
  EXPECT_EQ(records[0].velocity, Vec3{});
  EXPECT_EQ(records[0].angular_velocity, Vec3{});
  EXPECT_EQ(records[1].id, 1);
  EXPECT_EQ(records[1].position, (Vec3{0.5e-3, 0.25e-3, 0.125e-3}));
  EXPECT_EQ(records[1].diameter, 2.5e-5);
}

TEST_F(ParticleTable, CsvWithVelocitiesAndSpinInAnyColumnOrder) {
  const auto file = write("p.csv",
                          "wx,wy,wz,diameter,id,vz,vy,vx,z,y,x\n"
                          "10,20,30,4e-5,7,-3,-2,-1,3e-4,2e-4,1e-4\n");
  const auto records = read_particle_table(file);
  ASSERT_EQ(records.size(), 1u);
  const ParticleRecord& r = records[0];
  EXPECT_EQ(r.id, 7);
  EXPECT_EQ(r.position, (Vec3{1e-4, 2e-4, 3e-4}));
  EXPECT_EQ(r.diameter, 4e-5);
  EXPECT_EQ(r.velocity, (Vec3{-1, -2, -3}));
  EXPECT_EQ(r.angular_velocity, (Vec3{10, 20, 30}));
}

TEST_F(ParticleTable, BenchmarkWhitespaceFormat) {
  const auto file = write("particles.txt",
                          "# id x y z diameter vx vy vz  (SI units)\n"
                          "0   1.0e-4  2.0e-4\t3.0e-4  3.0e-5  0.1 0.2 0.3\n"
                          "# a remark between rows\n"
                          "1   4.0e-4  5.0e-4  6.0e-4  2.8e-5  0 0 -0.5\n");
  const auto records = read_particle_table(file);
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].id, 0);
  EXPECT_EQ(records[0].position, (Vec3{1e-4, 2e-4, 3e-4}));
  EXPECT_EQ(records[0].diameter, 3e-5);
  EXPECT_EQ(records[0].velocity, (Vec3{0.1, 0.2, 0.3}));
  EXPECT_EQ(records[1].id, 1);
  EXPECT_EQ(records[1].diameter, 2.8e-5);
  EXPECT_EQ(records[1].velocity, (Vec3{0, 0, -0.5}));
  EXPECT_EQ(records[1].angular_velocity, Vec3{});
}

TEST_F(ParticleTable, BenchmarkFormatWithSpin) {
  const auto file = write("particles.txt",
                          "# id x y z diameter vx vy vz wx wy wz\n"
                          "5 1e-4 1e-4 1e-4 3e-5 0 0 0 100 -200 300\n");
  const auto records = read_particle_table(file);
  ASSERT_EQ(records.size(), 1u);
  EXPECT_EQ(records[0].angular_velocity, (Vec3{100, -200, 300}));
}

TEST_F(ParticleTable, BadNumberNamesFileLineAndColumn) {
  fs::path file;
  const std::string what = error_of(
      "id,x,y,z,diameter\n"
      "1,1e-4,1e-4,1e-4,3e-5\n"
      "2,1e-4,abc,1e-4,3e-5\n",
      &file);
  EXPECT_TRUE(mentions(what, file.string() + ":3")) << what;
  EXPECT_TRUE(mentions(what, "'y'")) << what;
  EXPECT_TRUE(mentions(what, "abc")) << what;
}

TEST_F(ParticleTable, TrailingGarbageAndNonFiniteAreBadNumbers) {
  fs::path file;
  std::string what = error_of("id,x,y,z,diameter\n1,1e-4x,1e-4,1e-4,3e-5\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":2")) << what;
  what = error_of("id,x,y,z,diameter\n1,inf,1e-4,1e-4,3e-5\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":2")) << what;
  what = error_of("id,x,y,z,diameter\n1,nan,1e-4,1e-4,3e-5\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":2")) << what;
  what = error_of("id,x,y,z,diameter\n1.5,1e-4,1e-4,1e-4,3e-5\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":2")) << what;
  EXPECT_TRUE(mentions(what, "id")) << what;
}

TEST_F(ParticleTable, WrongColumnCountNamesLine) {
  fs::path file;
  const std::string what = error_of(
      "id,x,y,z,diameter\n"
      "1,1e-4,1e-4,1e-4,3e-5\n"
      "# skipped comment\n"
      "2,1e-4,1e-4,3e-5\n",
      &file);
  EXPECT_TRUE(mentions(what, file.string() + ":4")) << what;
  EXPECT_TRUE(mentions(what, "expected 5 columns, found 4")) << what;
}

TEST_F(ParticleTable, WrongColumnCountInBenchmarkFormat) {
  fs::path file;
  const std::string what =
      error_of("# id x y z diameter vx vy vz\n0 1e-4 1e-4 1e-4 3e-5 0 0\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":2")) << what;
  EXPECT_TRUE(mentions(what, "expected 8 columns, found 7")) << what;
}

TEST_F(ParticleTable, DuplicateIdNamesTheSecondLine) {
  fs::path file;
  const std::string what = error_of(
      "id,x,y,z,diameter\n"
      "4,1e-4,1e-4,1e-4,3e-5\n"
      "5,2e-4,1e-4,1e-4,3e-5\n"
      "4,3e-4,1e-4,1e-4,3e-5\n",
      &file);
  EXPECT_TRUE(mentions(what, file.string() + ":4")) << what;
  EXPECT_TRUE(mentions(what, "duplicate")) << what;
  EXPECT_TRUE(mentions(what, "4")) << what;
}

TEST_F(ParticleTable, IdThatIsNotAnExactIntegerNamesLineAndColumn) {
  for (const std::string id : {"1.5", "5.0294e+68", "-1e300", "9007199254740993e3"}) {
    fs::path file;
    const std::string what = error_of(
        "id,x,y,z,diameter\n1,1e-4,1e-4,1e-4,3e-5\n" + id + ",2e-4,1e-4,1e-4,3e-5\n", &file);
    EXPECT_TRUE(mentions(what, file.string() + ":3")) << id << ": " << what;
    EXPECT_TRUE(mentions(what, "'id'")) << id << ": " << what;
  }
}

TEST_F(ParticleTable, LargestExactIdIsRead) {
  const auto file = write("p.csv", "id,x,y,z,diameter\n-9007199254740992,1e-4,1e-4,1e-4,3e-5\n");
  EXPECT_EQ(read_particle_table(file).at(0).id, -9007199254740992LL);
}

TEST_F(ParticleTable, NonPositiveDiameter) {
  for (const std::string d : {"0", "-3e-5", "-0"}) {
    fs::path file;
    const std::string what =
        error_of("id,x,y,z,diameter\n1,1e-4,1e-4,1e-4,3e-5\n2,1e-4,1e-4,1e-4," + d + "\n", &file);
    EXPECT_TRUE(mentions(what, file.string() + ":3")) << d << ": " << what;
    EXPECT_TRUE(mentions(what, "diameter")) << d << ": " << what;
  }
}

TEST_F(ParticleTable, MissingColumnNamesIt) {
  fs::path file;
  const std::string what = error_of("id,x,y,z\n1,1e-4,1e-4,1e-4\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":1")) << what;
  EXPECT_TRUE(mentions(what, "missing column 'diameter'")) << what;
  EXPECT_TRUE(mentions(error_of("# id x z diameter\n1 1e-4 1e-4 3e-5\n"), "'y'"));
}

TEST_F(ParticleTable, UnknownColumnNamesIt) {
  fs::path file;
  const std::string what = error_of("id,x,y,z,diameter,mass\n1,1e-4,1e-4,1e-4,3e-5,1\n", &file);
  EXPECT_TRUE(mentions(what, file.string() + ":1")) << what;
  EXPECT_TRUE(mentions(what, "unknown column 'mass'")) << what;
}

TEST_F(ParticleTable, IncompleteVelocityGroupIsAnError) {
  const std::string what = error_of("id,x,y,z,diameter,vx,vy\n1,1e-4,1e-4,1e-4,3e-5,0,0\n");
  EXPECT_TRUE(mentions(what, "vx,vy,vz")) << what;
  EXPECT_TRUE(mentions(error_of("id,x,y,z,diameter,wz\n1,1e-4,1e-4,1e-4,3e-5,0\n"), "wx,wy,wz"));
}

TEST_F(ParticleTable, EmptyOrMissingFilesAreErrors) {
  EXPECT_TRUE(mentions(error_of(""), "empty"));
  EXPECT_TRUE(mentions(error_of("id,x,y,z,diameter\n\n"), "no particles"));
  EXPECT_THROW(read_particle_table(dir_ / "absent.csv"), Error);
}

TEST_F(ParticleTable, WriteThenReadIsBitExactInIdOrder) {
  dem::ParticleStore store;
  // Values with long decimal expansions, added out of id order.
  store.add(42, {1.0 / 3.0 * 1e-3, 0.1 + 0.2, std::nextafter(1e-4, 1.0)}, 15e-6 / 7.0, 4430.0,
            {-1.0 / 7.0, 2.0 / 9.0, 1e-300}, {1e5 / 3.0, -0.0, 12345.678901234567});
  store.add(-5, {std::sqrt(2.0) * 1e-4, std::exp(-10.0), 0.0}, 1.3e-5, 4430.0, {}, {});
  store.add(7, {2.5e-4, 5e-4, 7.5e-4}, std::sqrt(3.0) * 1e-5, 4430.0, {0, 0, -9.81e-3},
            {0, 1e-9, 0});
  const fs::path file = dir_ / "state.csv";
  write_particle_csv(file, store);

  std::ifstream in(file);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "id,x,y,z,diameter,vx,vy,vz,wx,wy,wz");

  const auto records = read_particle_table(file);
  ASSERT_EQ(records.size(), store.size());
  // Written in increasing id: -5 (store index 1), 7 (index 2), 42 (index 0).
  const std::size_t expected_index[] = {1, 2, 0};
  for (std::size_t k = 0; k < records.size(); ++k) {
    const std::size_t i = expected_index[k];
    const ParticleRecord& r = records[k];
    EXPECT_EQ(r.id, store.id[i]);
    EXPECT_EQ(r.position, store.position[i]) << "id " << r.id;
    EXPECT_EQ(r.diameter, 2.0 * store.radius[i]) << "id " << r.id;
    EXPECT_EQ(r.velocity, store.velocity[i]) << "id " << r.id;
    EXPECT_EQ(r.angular_velocity, store.angular_velocity[i]) << "id " << r.id;
  }

  // Writing what was read gives the same file again.
  dem::ParticleStore again;
  for (const auto& r : records)
    again.add(r.id, r.position, 0.5 * r.diameter, 4430.0, r.velocity, r.angular_velocity);
  const fs::path second = dir_ / "state2.csv";
  write_particle_csv(second, again);
  std::ifstream a(file), b(second);
  const std::string text_a((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
  const std::string text_b((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text_a, text_b);
}

TEST_F(ParticleTable, WriteToImpossiblePathIsAnError) {
  dem::ParticleStore store;
  store.add(1, {}, 1e-5, 4430.0);
  EXPECT_THROW(write_particle_csv(dir_ / "no-such-folder" / "x.csv", store), Error);
}

}  // namespace
}  // namespace spreadsim::io
