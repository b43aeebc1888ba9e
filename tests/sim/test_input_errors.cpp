// Bad input gets an InputError that names the file and the key.

#include <gtest/gtest.h>

#include <fstream>

#include "oto/sim/errors.hpp"
#include "oto/sim/run_config.hpp"
#include "oto/sim/scenario.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
namespace {

namespace fs = std::filesystem;

class InputErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oto_input_errors_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
    TriangleMesh room = testing::box_room(10, 8, 3);
    testing::add_box(room, {6, 2, 0}, {7, 3, 2});  // an obstacle
    save_obj(room, dir_ / "room.obj");
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  fs::path world(const std::string& start = "[2, 2, 0]", const std::string& mesh = "room.obj",
                 const std::string& extra = "") {
    return write("world.yaml", "name: room\nmesh: " + mesh + "\nstart:\n  position_m: " + start +
                                   "\n  yaw_deg: 0\nbounds:\n  min_m: [0, 0, -1]\n  max_m: [10, 8, 4]\n" +
                                   extra);
  }
  // Expects an InputError whose message names the file (and the key, if given).
  template <class F>
  void expect_error(F&& f, const fs::path& file, const std::string& key, const std::string& what) {
    try {
      f();
      FAIL() << "no error for " << what;
    } catch (const InputError& e) {
      EXPECT_EQ(e.file(), file.string()) << e.what();
      EXPECT_EQ(e.key(), key) << e.what();
      const std::string msg = e.what();
      EXPECT_NE(msg.find(file.string()), std::string::npos) << msg;
      if (!key.empty()) {
        EXPECT_NE(msg.find(key), std::string::npos) << msg;
      }
      EXPECT_EQ(msg.find('\n'), std::string::npos) << "must be one line: " << msg;
    }
  }
  fs::path dir_;
};

TEST_F(InputErrors, ValidWorldLoads) {
  Scenario s(world(), RunConfig{});
  EXPECT_EQ(s.spec().name, "room");
  EXPECT_NEAR(s.start().position_W.z(), 0.0, 1e-6);
}

TEST_F(InputErrors, MissingMesh) {
  const auto w = world("[2, 2, 0]", "nothing.obj");
  expect_error([&] { Scenario(w, RunConfig{}); }, dir_ / "nothing.obj", "", "missing mesh");
}

TEST_F(InputErrors, CorruptAndEmptyMeshes) {
  write("corrupt.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7 garbage\n\x01\x02\x03");
  const auto w = world("[2, 2, 0]", "corrupt.obj");
  expect_error([&] { Scenario(w, RunConfig{}); }, dir_ / "corrupt.obj", "", "corrupt mesh");
  write("empty.obj", "# nothing\nv 0 0 0\nv 1 0 0\n");
  const auto w2 = world("[2, 2, 0]", "empty.obj");
  expect_error([&] { Scenario(w2, RunConfig{}); }, dir_ / "empty.obj", "", "empty mesh");
}

TEST_F(InputErrors, WorldYamlErrors) {
  const auto bad_syntax = write("syntax.yaml", "name: [unclosed\nmesh: room.obj\n");
  expect_error([&] { load_world_spec(bad_syntax); }, bad_syntax, "", "syntax");
  const auto w = world("[2, 2, 0]", "room.obj", "colour: blue\n");
  expect_error([&] { load_world_spec(w); }, w, "colour", "unknown key");
  const auto w2 = world("[2, two, 0]");
  expect_error([&] { load_world_spec(w2); }, w2, "start.position_m", "wrong type");
  const auto w3 = world("[20, 2, 0]");
  expect_error([&] { load_world_spec(w3); }, w3, "start.position_m", "outside bounds");
}

TEST_F(InputErrors, ImpossibleStartPoses) {
  const auto inside = world("[6.5, 2.5, 0]");
  expect_error([&] { Scenario(inside, RunConfig{}); }, inside, "start.position_m", "inside obstacle");
  const auto wall = world("[0.1, 4, 0]");
  expect_error([&] { Scenario(wall, RunConfig{}); }, wall, "start.position_m", "against a wall");
  const auto floating = world("[2, 2, 2]");
  expect_error([&] { Scenario(floating, RunConfig{}); }, floating, "start.position_m", "in the air");
}

TEST_F(InputErrors, RunConfigErrors) {
  const auto unknown = write("c1.yaml", "lidar:\n  chanels: 16\n");
  expect_error([&] { load_run_config({unknown}); }, unknown, "lidar.chanels", "unknown key");
  const auto type = write("c2.yaml", "vehicle:\n  max_speed_mps: fast\n");
  expect_error([&] { load_run_config({type}); }, type, "vehicle.max_speed_mps", "wrong type");
  const auto range = write("c3.yaml", "lidar:\n  max_range_m: -5\n");
  expect_error([&] { load_run_config({range}); }, range, "lidar.max_range_m", "negative range");
  const auto zero = write("c4.yaml", "lidar:\n  channels: 0\n");
  expect_error([&] { load_run_config({zero}); }, zero, "lidar.channels", "0 channels");
  const auto speed = write("c5.yaml", "vehicle:\n  max_speed_mps: 0\n");
  expect_error([&] { load_run_config({speed}); }, speed, "vehicle.max_speed_mps", "speed 0");
  const auto body = write("c6.yaml", "vehicle:\n  body:\n    footprint_radius_m: -1\n");
  expect_error([&] { load_run_config({body}); }, body, "vehicle.body.footprint_radius_m", "radius");
  const auto syntax = write("c7.yaml", "lidar: {channels: 16\n");
  expect_error([&] { load_run_config({syntax}); }, syntax, "", "syntax");
  const auto missing = dir_ / "absent.yaml";
  expect_error([&] { load_run_config({missing}); }, missing, "", "missing file");
  // Layering: a later file overrides an earlier one.
  const auto a = write("a.yaml", "lidar:\n  preset: vlp16_real\n");
  const auto b = write("b.yaml", "lidar:\n  max_range_m: 20\n");
  const RunConfig c = load_run_config({a, b});
  EXPECT_EQ(c.lidar.azimuth_samples, 1800);
  EXPECT_DOUBLE_EQ(c.lidar.max_range_m, 20.0);
}

}  // namespace
}  // namespace oto::sim

namespace oto::sim {
namespace {

TEST(CommittedConfigs, EveryFileInConfigsLoads) {
  size_t n = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::filesystem::path(OTO_SOURCE_DIR) / "configs")) {
    if (e.path().extension() != ".yaml") continue;
    EXPECT_NO_THROW(load_run_config({e.path()})) << e.path();
    ++n;
  }
  EXPECT_GE(n, 2u);
  const RunConfig real = load_run_config({std::filesystem::path(OTO_SOURCE_DIR) / "configs" / "lidar_vlp16_real.yaml"});
  EXPECT_EQ(real.lidar.azimuth_samples, 1800);
  EXPECT_DOUBLE_EQ(real.lidar.rate_hz, 10.0);
}

}  // namespace
}  // namespace oto::sim
