// Vehicle kinematics: limits, ground following on a ramp, refused collisions.

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

#include "driven_vehicle.hpp"
#include "oto/sim/vehicle.hpp"
#include "test_meshes.hpp"

namespace oto::sim {
using testing::DrivenConfig;
using testing::DrivenVehicle;
namespace {

constexpr double kDt = 0.02;

TriangleMesh open_floor() {
  TriangleMesh m;
  testing::add_quad(m, {-50, -50, 0}, {50, -50, 0}, {50, 50, 0}, {-50, 50, 0});
  return m;
}

Path path_of(std::initializer_list<Eigen::Vector3d> pts) { return Path{pts}; }

TEST(Vehicle, RespectsSpeedAccelerationAndYawRateLimits) {
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const DrivenConfig cfg;
  DrivenVehicle v(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  v.set_path(path_of({{20, 0, 0}, {20, 15, 0}, {-10, 15, 0}, {-10, -20, 0}}));
  double prev_speed = 0, prev_yaw = 0, max_speed = 0;
  int steps = 0;
  while (v.has_path() && steps < 20000) {
    v.step(kDt);
    const VehicleState& s = v.state();
    EXPECT_LE(s.speed_mps, cfg.vehicle.max_speed_mps + 1e-9);
    EXPECT_LE(std::abs(s.speed_mps - prev_speed), cfg.vehicle.max_accel_mps2 * kDt + 1e-9);
    const double dyaw = std::remainder(s.pose.yaw_rad - prev_yaw, 2 * std::numbers::pi);
    EXPECT_LE(std::abs(dyaw), cfg.vehicle.max_yaw_rate_dps * std::numbers::pi / 180 * kDt + 1e-9);
    max_speed = std::max(max_speed, s.speed_mps);
    prev_speed = s.speed_mps;
    prev_yaw = s.pose.yaw_rad;
    ++steps;
  }
  EXPECT_FALSE(v.has_path());  // arrived
  EXPECT_NEAR(v.state().pose.position_W.x(), -10, 0.3);
  EXPECT_NEAR(v.state().pose.position_W.y(), -20, 0.3);
  EXPECT_NEAR(max_speed, cfg.vehicle.max_speed_mps, 1e-9);  // long legs reach full speed
  EXPECT_EQ(v.refused_steps(), 0);
}

TEST(Vehicle, TurnsInPlaceWhenHeadingErrorIsLarge) {
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0, 0, 0}, 0.0});
  v.set_path(path_of({{-10, 0, 0}}));  // straight behind
  for (int i = 0; i < 40; ++i) v.step(kDt);  // 0.8 s at <= 90 deg/s: < 72 deg turned
  EXPECT_NEAR(v.state().pose.position_W.x(), 0.0, 1e-12);
  EXPECT_NEAR(v.state().pose.position_W.y(), 0.0, 1e-12);
  EXPECT_GT(std::abs(v.state().pose.yaw_rad), 1.0);
}

TEST(Vehicle, DrivesUpARampByOneDeckHeight) {
  const float rise = 3.5f, run = rise / 0.12f;  // 12 % grade, like the garage ramps
  const TriangleMesh m = testing::ramp_world(rise, run);
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{5, 3, 0}, 0.0});
  v.set_path(path_of({{10 + run + 5, 3, rise}}));
  double max_z = 0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    max_z = std::max(max_z, v.state().pose.position_W.z());
  }
  EXPECT_FALSE(v.has_path());
  EXPECT_NEAR(v.state().pose.position_W.z(), rise, 1e-3);
  EXPECT_LE(max_z, rise + 1e-3);
  EXPECT_EQ(v.refused_steps(), 0);
  // And back down.
  v.set_path(path_of({{5, 3, 0}}));
  for (int i = 0; i < 5000 && v.has_path(); ++i) v.step(kDt);
  EXPECT_NEAR(v.state().pose.position_W.z(), 0.0, 1e-3);
}

TEST(Vehicle, RefusesAndCountsACollision) {
  TriangleMesh m = open_floor();
  testing::add_box(m, {5, -5, 0}, {5.2f, 5, 2});  // wall across the path
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0, 0, 0}, 0.0});
  v.set_path(path_of({{10, 0, 0}}));
  double max_x = 0;
  for (int i = 0; i < 500; ++i) {
    v.step(kDt);
    max_x = std::max(max_x, v.state().pose.position_W.x());
  }
  EXPECT_TRUE(v.has_path());  // never arrives
  EXPECT_LT(max_x, 5.0 - 0.3 + 1e-6);  // the body never enters the wall
  EXPECT_GT(max_x, 5.0 - 0.3 - 0.05);  // but gets right up to it
  EXPECT_GE(v.collision_events(), 1);
  EXPECT_GT(v.refused_steps(), 1);
  EXPECT_EQ(v.last_refusal(), Placement::kCollision);
}

// Backing off a little (less than a vehicle length) and pushing again is the
// same contact; driving clear
// of the wall and hitting it again is a second one.
TEST(Vehicle, OneContactIsOneCollisionEvent) {
  TriangleMesh m = open_floor();
  testing::add_box(m, {5, -5, 0}, {5.2f, 5, 2});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0, 0, 0}, 0.0});
  auto drive = [&](const Eigen::Vector3d& goal, int steps) {
    v.set_path(path_of({goal}));
    for (int i = 0; i < steps && v.has_path(); ++i) v.step(kDt);
  };
  drive({10, 0, 0}, 300);
  EXPECT_EQ(v.collision_events(), 1);
  drive({4.1, 0, 0}, 600);  // back off about 0.35 m (the goal counts as reached 0.25 m short)
  EXPECT_LT(v.state().pose.position_W.x(), 4.5);
  drive({10, 0, 0}, 600);
  EXPECT_EQ(v.collision_events(), 1);
  drive({2, 0, 0}, 2000);   // well clear
  EXPECT_LT(v.state().pose.position_W.x(), 2.3);
  drive({10, 0, 0}, 2000);
  EXPECT_EQ(v.collision_events(), 2);
}

TEST(Vehicle, RefusesToDriveOffALedge) {
  TriangleMesh m;
  testing::add_quad(m, {-10, -10, 2}, {5, -10, 2}, {5, 10, 2}, {-10, 10, 2});  // deck edge at x=5
  testing::add_quad(m, {-10, -10, 0}, {30, -10, 0}, {30, 10, 0}, {-10, 10, 0});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0, 0, 2}, 0.0});
  v.set_path(path_of({{10, 0, 0}}));
  for (int i = 0; i < 500; ++i) v.step(kDt);
  EXPECT_NEAR(v.state().pose.position_W.z(), 2.0, 1e-6);
  EXPECT_LE(v.state().pose.position_W.x(), 5.0 + 0.05);
  EXPECT_EQ(v.last_refusal(), Placement::kNoGround);
}

}  // namespace
}  // namespace oto::sim

namespace oto::sim {
using testing::DrivenConfig;
using testing::DrivenVehicle;
namespace {

TEST(Vehicle, FollowsAPathThatReversesOntoItself) {
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0, 0, 0}, 0.0});
  // Out to a dead end and back along the same line, then on to another point.
  v.set_path(path_of({{10, 0, 0}, {0, 0, 0}, {0, 5, 0}}));
  double max_x = 0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    max_x = std::max(max_x, v.state().pose.position_W.x());
  }
  EXPECT_FALSE(v.has_path());
  EXPECT_GT(max_x, 9.5);  // really went to the dead end
  EXPECT_NEAR(v.state().pose.position_W.y(), 5.0, 0.3);
}

// Along +x from the origin until x = 10, at full speed there.
void run_up_to_x10(DrivenVehicle& v, const DrivenConfig& cfg) {
  v.set_path(path_of({{40, 0, 0}}));
  while (v.state().pose.position_W.x() < 10.0) v.step(kDt);
  ASSERT_NEAR(v.state().speed_mps, cfg.vehicle.max_speed_mps, 1e-9);
}

TEST(Vehicle, SharpNewPathWaitsWhileBrakingOnTheOldOne) {
  // At full speed along +x, a replan sends the vehicle left (a 90 degree
  // turn at its position). It must not swing wide: it brakes on the old
  // path, then turns where it is slow enough, and gets to the new goal.
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const DrivenConfig cfg;
  DrivenVehicle v(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  ASSERT_NO_FATAL_FAILURE(run_up_to_x10(v, cfg));
  const double x_switch = v.state().pose.position_W.x();
  v.set_path(path_of({{x_switch, 10, 0}}));
  double max_dx = 0.0, min_y = 0.0, y_while_fast = 0.0;
  bool braking = true;
  int steps = 0;
  while (v.has_path() && steps++ < 5000) {
    v.step(kDt);
    max_dx = std::max(max_dx, v.state().pose.position_W.x() - x_switch);
    min_y = std::min(min_y, v.state().pose.position_W.y());
    // Until it has slowed down, it stays on the old path.
    braking = braking && v.state().speed_mps > cfg.follower.corner_speed_mps + 0.15;
    if (braking) y_while_fast = std::max(y_while_fast, std::abs(v.state().pose.position_W.y()));
  }
  EXPECT_LT(y_while_fast, 0.01);
  // Braking from 2 m/s to corner speed at 2.5 m/s^2 takes 0.77 m; the turn
  // itself adds little. A swing at speed would overshoot by well over a metre.
  EXPECT_LT(max_dx, 0.9);
  EXPECT_GT(min_y, -0.05);
  EXPECT_NEAR(v.state().pose.position_W.y(), 10.0, 0.3);
  EXPECT_EQ(v.refused_steps(), 0);
}


TEST(Vehicle, APathTakenAfterBrakingIsJoinedFromWhereTheVehicleIs) {
  // GBP on the maze, seed 5: a path starting where the vehicle was and
  // turning sharply came at speed; the vehicle braked 0.4 m on along its old
  // path, then steered from there onto the new path's first leg, cutting
  // across its corner into a wall the path kept clear of. It must drive back
  // to where the path starts and turn there.
  TriangleMesh m = open_floor();
  testing::add_box(m, {10.45f, -3, 0}, {11.5f, -0.5f, 1});  // beside the new path's first leg, past its start
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const DrivenConfig cfg;
  DrivenVehicle v(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  ASSERT_NO_FATAL_FAILURE(run_up_to_x10(v, cfg));
  const Eigen::Vector3d start = v.state().pose.position_W;
  v.set_path(path_of({start, {start.x(), -10, 0}}));
  double max_x = 0.0, max_x_beside_the_wall = 0.0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    const Eigen::Vector3d p = v.state().pose.position_W;
    max_x = std::max(max_x, p.x());
    if (p.y() < -0.2) max_x_beside_the_wall = std::max(max_x_beside_the_wall, p.x());
  }
  EXPECT_GT(max_x, start.x() + 0.3);  // it did brake past the start (the case at hand)
  EXPECT_LT(max_x_beside_the_wall, start.x() + 0.1);
  EXPECT_EQ(v.refused_steps(), 0);
  EXPECT_EQ(v.collision_events(), 0);
  EXPECT_NEAR(v.state().pose.position_W.y(), -10.0, 0.3);
}

TEST(Vehicle, APathTakenAfterBrakingALittleIsJoinedWhereItIsClosest) {
  // GBP on the maze, seed 2, t = 702 s: a sharp path that waited while the
  // vehicle braked was taken less than half a lookahead past its start. The
  // vehicle dropped that start as "where it already is" and steered straight
  // for the far end of the long first leg, along a line up to 0.3 m off the
  // leg, into a wall corner the leg kept clear of. It must get onto the leg
  // first and then follow it.
  const DrivenConfig cfg;
  TriangleMesh m = open_floor();
  // The new path's first leg runs along x = x0 (the vehicle's x when the
  // path comes, about 0.24 m); a wall 0.4 m beside it from 0.5 m on.
  testing::add_box(m, {0.64f, -4, 0}, {1.5f, -0.5f, 1});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  v.set_path(path_of({{40, 0, 0}}));
  while (v.state().speed_mps < 1.1) v.step(kDt);
  const Eigen::Vector3d start = v.state().pose.position_W;
  ASSERT_NEAR(start.x(), 0.24, 0.03);
  v.set_path(path_of({start, {start.x(), -10, 0}}));
  double max_x = 0.0, max_dx_beside_the_wall = -1.0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    const Eigen::Vector3d p = v.state().pose.position_W;
    max_x = std::max(max_x, p.x());
    if (p.y() < -0.3) max_dx_beside_the_wall = std::max(max_dx_beside_the_wall, p.x() - start.x());
  }
  // It braked on past the start, but by less than half a lookahead (the case at hand).
  EXPECT_GT(max_x - start.x(), 0.15);
  EXPECT_LT(max_x - start.x(), 0.5 * cfg.follower.lookahead_m);
  EXPECT_LT(max_dx_beside_the_wall, 0.1);
  EXPECT_EQ(v.refused_steps(), 0);
  EXPECT_NEAR(v.state().pose.position_W.y(), -10.0, 0.3);
}

TEST(Vehicle, APathTakenAfterBrakingFarIsNotJoinedBehindTheVehicle) {
  // OTO on the garage, seed 8, t = 2916 s (turned so the vehicle runs along
  // +x): a car's side 0.33 m to the left of the vehicle's line. A new path
  // started at the centre of the robot's cell, a little behind and to the
  // left, and then bent right and on, away from the car. It waited while the
  // vehicle braked 0.4 m on; the vehicle, then more than half a lookahead
  // past the path's start, steered back towards that start, swung left and
  // touched the car. It must join the path where it is closest instead.
  const DrivenConfig cfg;
  TriangleMesh m = open_floor();
  // Where the vehicle is when the path comes (the same run without the car).
  const Raycaster open_caster(m);
  const Terrain open_terrain(open_caster, BodyConfig{});
  DrivenVehicle probe(cfg, open_terrain, Pose2_5{{0, 0, 0}, 0.0});
  ASSERT_NO_FATAL_FAILURE(run_up_to_x10(probe, cfg));
  const Eigen::Vector3d p0 = probe.state().pose.position_W;
  testing::add_box(m, {static_cast<float>(p0.x() + 0.46), 0.33f, 0}, {static_cast<float>(p0.x() + 4.0), 2.0f, 1});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  ASSERT_NO_FATAL_FAILURE(run_up_to_x10(v, cfg));
  auto at = [&](double dx, double dy) { return Eigen::Vector3d(p0.x() + dx, dy, 0); };
  const Path path = path_of({at(-0.04, 0.12), at(0.19, -0.10), at(0.27, -0.16), at(0.37, -0.18), at(2.06, -0.18),
                             at(8.0, -0.18)});
  v.set_path(path);
  // The old path runs straight along +x: the first heading change is where
  // the new path was taken.
  std::optional<Eigen::Vector3d> taken_at;
  double max_y = 0.0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    if (!taken_at && std::abs(v.state().pose.yaw_rad) > 1e-9) taken_at = v.state().pose.position_W;
    max_y = std::max(max_y, v.state().pose.position_W.y());
  }
  ASSERT_TRUE(taken_at.has_value());
  // It braked on past the start by more than half a lookahead (the case at hand).
  EXPECT_GT((*taken_at - path.waypoints_W.front()).head<2>().norm(), 0.5 * cfg.follower.lookahead_m);
  EXPECT_LT(max_y, 0.01);                   // it never turned towards the car
  EXPECT_EQ(v.refused_steps(), 0);
  EXPECT_EQ(v.collision_events(), 0);
  EXPECT_NEAR(v.state().pose.position_W.x(), p0.x() + 8.0, 0.3);
}

TEST(Vehicle, APathStartingAFewCentimetresBehindIsJoinedWithoutTurning) {
  // A planner starts its path at the centre of the robot's map cell: the
  // vehicle drives on along the path instead of turning back to that point.
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  DrivenVehicle v(DrivenConfig{}, terrain, Pose2_5{{0.04, 0, 0}, -std::numbers::pi / 2});
  v.set_path(path_of({{0, 0.05, 0}, {0, -10, 0}}));
  double max_yaw_change = 0.0;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    max_yaw_change = std::max(
        max_yaw_change, std::abs(std::remainder(v.state().pose.yaw_rad + std::numbers::pi / 2, 2 * std::numbers::pi)));
  }
  EXPECT_LT(max_yaw_change, 0.2);
  EXPECT_NEAR(v.state().pose.position_W.y(), -10.0, 0.3);
}

TEST(Vehicle, ReversalOnACollinearPathWaitsForItsVertex) {
  // Garage tare seed 1 at t = 705.9 s: a path ran 2.1 m ahead along the
  // vehicle's line and came back along it. Its return leg, on the line the
  // vehicle had drifted onto, was a few millimetres nearer than the leg the
  // vehicle was on, so the follower skipped to it 1.2 m early and turned
  // round at 2 m/s, swinging half a metre sideways into a car. A reversal is
  // a sharp corner: the vehicle drives to its vertex, slowed, and turns there.
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const DrivenConfig cfg;
  // It comes in at full speed, heading 3 degrees left of the new path.
  DrivenVehicle v(cfg, terrain, Pose2_5{{0.55, -10, 0}, std::numbers::pi / 2 + 0.052});
  v.set_path(path_of({{0.03, 0, 0}, {-0.5, 10, 0}}));
  while (v.state().pose.position_W.y() < 0.0) v.step(kDt);
  ASSERT_GT(v.state().speed_mps, 1.9);
  v.set_path(path_of({{0.0, 2.1, 0}, {0.0, -6, 0}}));
  double max_y = -10, max_abs_x = 0, y_at_turn = 0;
  bool turned = false;
  for (int i = 0; i < 5000 && v.has_path(); ++i) {
    v.step(kDt);
    const Eigen::Vector3d p = v.state().pose.position_W;
    max_y = std::max(max_y, p.y());
    max_abs_x = std::max(max_abs_x, std::abs(p.x()));
    if (!turned && std::abs(std::remainder(v.state().pose.yaw_rad - std::numbers::pi / 2, 2 * std::numbers::pi)) > 0.3) {
      turned = true;
      y_at_turn = p.y();
    }
  }
  EXPECT_FALSE(v.has_path());
  EXPECT_GT(max_y, 2.1 - 0.15);       // got to the vertex
  EXPECT_GT(y_at_turn, 2.1 - 0.3);    // and only turned there
  EXPECT_LT(max_abs_x, 0.15);         // no swing sideways
  EXPECT_NEAR(v.state().pose.position_W.y(), -6.0, 0.3);
}

}  // namespace
// The body alone: it takes velocity commands within its limits, signed.
TEST(VehicleBody, ReversesOnANegativeSpeedCommandWithinTheAccelerationLimit) {
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const VehicleConfig cfg;
  Vehicle body(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  double prev = 0.0;
  for (int i = 0; i < 100; ++i) {  // 2 s of "back up at 5 m/s"
    body.step(VelocityCommand{-5.0, 0.0}, kDt);
    EXPECT_LE(std::abs(body.state().speed_mps - prev), cfg.max_accel_mps2 * kDt + 1e-12);
    prev = body.state().speed_mps;
  }
  EXPECT_NEAR(body.state().speed_mps, -cfg.max_speed_mps, 1e-9);  // capped at the limit
  EXPECT_LT(body.state().pose.position_W.x(), -2.0);
  EXPECT_NEAR(body.state().pose.yaw_rad, 0.0, 1e-12);  // backing up, not turning round
  EXPECT_NEAR(body.odometry().commanded_speed_mps, -cfg.max_speed_mps, 1e-12);
}

TEST(VehicleBody, ClampsTheYawRateAndHoldsOnAHoldCommand) {
  const TriangleMesh m = open_floor();
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  const VehicleConfig cfg;
  Vehicle body(cfg, terrain, Pose2_5{{0, 0, 0}, 0.0});
  body.step(VelocityCommand{0.0, 100.0}, kDt);
  EXPECT_NEAR(body.state().pose.yaw_rad, cfg.max_yaw_rate_dps * std::numbers::pi / 180 * kDt, 1e-12);
  const VehicleState before = body.state();
  EXPECT_EQ(body.step(VelocityCommand{2.0, 1.0, true}, kDt), StepOutcome::kIdle);
  EXPECT_EQ(body.state().pose.yaw_rad, before.pose.yaw_rad);
  EXPECT_EQ(body.state().speed_mps, before.speed_mps);
}

TEST(VehicleBody, ReportsContactInItsOdometryButNoReason) {
  TriangleMesh m = open_floor();
  testing::add_box(m, {2, -5, 0}, {3, 5, 2});
  const Raycaster caster(m);
  const Terrain terrain(caster, BodyConfig{});
  Vehicle body(VehicleConfig{}, terrain, Pose2_5{{0, 0, 0}, 0.0});
  bool contact = false;
  for (int i = 0; i < 200; ++i) {
    body.step(VelocityCommand{1.0, 0.0}, kDt);
    contact = contact || body.odometry().contact;
  }
  EXPECT_TRUE(contact);
  EXPECT_LT(body.state().pose.position_W.x(), 2.0 - 0.3 + 1e-9);  // the footprint stops at the wall
}

}  // namespace oto::sim
