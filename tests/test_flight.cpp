// The viewer's flight model without a window: keys, drags, speed, presets, playback and
// the clamps that keep the camera usable.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "airport/builtin_scene.h"
#include "airport/terrain.h"
#include "camera/flight.h"
#include "scene/scene.h"

using namespace tarmac;

namespace {

// Level at 10 m, looking along +X, no playback.
Flight levelFlight() {
    Flight f = createFlight(builtinScene(), Camera{{0, 0, 10}, {100, 0, 10}, 45});
    EXPECT_FALSE(f.playing);
    return f;
}

void expectNear(glm::dvec3 a, glm::dvec3 b, double tol = 1e-9) {
    EXPECT_NEAR(a.x, b.x, tol);
    EXPECT_NEAR(a.y, b.y, tol);
    EXPECT_NEAR(a.z, b.z, tol);
}

} // namespace

TEST(Flight, StartsAtTheGivenCameraOrTheTouchdownView) {
    Flight f = levelFlight();
    Camera c = flightCamera(f);
    expectNear(c.eye, {0, 0, 10});
    expectNear(glm::normalize(c.target - c.eye), {1, 0, 0});
    Flight d = createFlight(builtinScene());
    expectNear(flightCamera(d).eye, defaultCamera(builtinScene()).eye);
}

TEST(Flight, KeysMoveAlongTheViewAtTheSpeed) {
    Flight f = levelFlight();
    FlightKeys forward;
    forward.forward = true;
    advanceFlight(f, forward, 0.5);
    expectNear(f.eye, {10, 0, 10}); // 20 m/s for half a second
    FlightKeys fastRight;
    fastRight.right = fastRight.fast = true;
    advanceFlight(f, fastRight, 0.1);
    expectNear(f.eye, {10, -10, 10}); // right of +X is -Y; Shift is five times faster
    FlightKeys upAndForward;
    upAndForward.up = upAndForward.forward = true;
    advanceFlight(f, upAndForward, 1.0);
    expectNear(f.eye, {10 + 20 / std::sqrt(2.0), -10, 10 + 20 / std::sqrt(2.0)}); // diagonals are not faster
    glm::dvec3 before = f.eye;
    advanceFlight(f, FlightKeys{}, 1.0);
    expectNear(f.eye, before); // nothing held, nothing moves
}

TEST(Flight, NeverBelowTheFloorNorVerticalNorNaN) {
    Flight f = levelFlight();
    FlightKeys down;
    down.down = true;
    advanceFlight(f, down, 10);
    EXPECT_DOUBLE_EQ(f.eye.z, kEyeHeightFloor);
    dragLook(f, 0, -1e6); // dragging up a long way
    EXPECT_DOUBLE_EQ(f.pitchDeg, 89.9);
    dragLook(f, 0, 2e6);
    EXPECT_DOUBLE_EQ(f.pitchDeg, -89.9);
    dragLook(f, 2400.0 / kDegreesPerPixel * 1.0, 0); // yaw wraps into (-180, 180]
    EXPECT_LE(std::abs(f.yawDeg), 180.0);
    f.eye.x = std::numeric_limits<double>::quiet_NaN();
    advanceFlight(f, FlightKeys{}, 0.1);
    expectNear(f.eye, f.presets[0].eye); // back to the touchdown view
}

TEST(Flight, SpeedStepsWithinBounds) {
    Flight f = levelFlight();
    applyFlightCommand(f, FlightCommand::Faster);
    EXPECT_DOUBLE_EQ(f.speed, kFlightSpeed * 1.5);
    applyFlightCommand(f, FlightCommand::Slower);
    applyFlightCommand(f, FlightCommand::Slower);
    EXPECT_DOUBLE_EQ(f.speed, kFlightSpeed / 1.5);
    scrollSpeed(f, 2);
    EXPECT_DOUBLE_EQ(f.speed, kFlightSpeed / 1.5 * 1.25 * 1.25);
    scrollSpeed(f, 1000);
    EXPECT_DOUBLE_EQ(f.speed, kMaxFlightSpeed);
    scrollSpeed(f, -1e5);
    EXPECT_DOUBLE_EQ(f.speed, kMinFlightSpeed);
    applyFlightCommand(f, FlightCommand::Reset);
    EXPECT_DOUBLE_EQ(f.speed, kFlightSpeed);
    expectNear(f.eye, f.presets[0].eye);
}

TEST(Flight, PresetViews) {
    const Scene scene = builtinScene();
    Flight f = levelFlight();
    applyFlightCommand(f, FlightCommand::TopView);
    glm::dvec2 lo, hi;
    sceneBounds(scene, lo, hi);
    Camera top = flightCamera(f);
    EXPECT_NEAR(top.eye.x, 0.5 * (lo.x + hi.x), 1e-6);
    EXPECT_NEAR(top.eye.y, 0.5 * (lo.y + hi.y), 1e-6);
    EXPECT_GT(top.eye.z, 500); // the whole airport in view
    EXPECT_DOUBLE_EQ(f.pitchDeg, -89.9); // straight down, just short of vertical
    applyFlightCommand(f, FlightCommand::ApproachView);
    expectNear(flightCamera(f).eye, f.approach.keys[3].camera.eye);
    applyFlightCommand(f, FlightCommand::TouchdownView);
    expectNear(flightCamera(f).eye, defaultCamera(scene).eye);
}

TEST(Flight, PlaysTheApproachUntilItEndsOrIsTakenOver) {
    Flight f = levelFlight();
    applyFlightCommand(f, FlightCommand::TogglePlayback);
    ASSERT_TRUE(f.playing);
    advanceFlight(f, FlightKeys{}, 1.0);
    expectNear(flightCamera(f).eye, evaluatePath(f.approach, 1.0).eye, 1e-6);
    FlightKeys forward;
    forward.forward = true;
    advanceFlight(f, forward, 0.1); // a key held while playing: the path plays on
    EXPECT_TRUE(f.playing);
    dragLook(f, 10, 0); // a drag takes over
    EXPECT_FALSE(f.playing);
    applyFlightCommand(f, FlightCommand::TogglePlayback);
    for (double t = 0; t <= f.approach.duration() + 0.5; t += 0.25) advanceFlight(f, FlightKeys{}, 0.25);
    EXPECT_FALSE(f.playing); // it stops at the end of the path
    advanceFlight(f, forward, 0.1);
    EXPECT_FALSE(f.playing);
}

TEST(Flight, ScriptedCameraRunsThePathEndToEnd) {
    CameraPath path = approachPath(builtinScene());
    Camera fixed{{1, 2, 3}, {4, 5, 6}, 30};
    expectNear(scriptedCamera(path, fixed, 0, 12).eye, path.keys.front().camera.eye, 1e-6);
    expectNear(scriptedCamera(path, fixed, 11, 12).eye, path.keys.back().camera.eye, 1e-6);
    expectNear(scriptedCamera(std::nullopt, fixed, 5, 12).eye, fixed.eye);
}

// Over terrain (the built-in hill) the presets and the approach stand as high over the
// ground as they do over z = 0, and the flight's floor follows the ground: descending
// into the hill stops 0.5 m above it, not at z = 0.5 (the touchdown view had been 11 m
// inside the hill).
TEST(Flight, KeepsAboveTerrain) {
    const Scene scene = builtinScene();
    const TerrainHeights heights(hillTerrain());
    const GroundHeight ground = [&](glm::dvec2 p) { return heights.at(p).value_or(0); };
    Flight plane = createFlight(scene), hill = createFlight(scene, std::nullopt, ground);
    for (int k = 0; k < 3; ++k) {
        SCOPED_TRACE(k);
        glm::dvec3 eye = hill.presets[k].eye;
        EXPECT_NEAR(eye.z - ground(glm::dvec2(eye)), plane.presets[k].eye.z, 1e-9);
        EXPECT_NEAR(hill.presets[k].target.z - ground(glm::dvec2(hill.presets[k].target)), plane.presets[k].target.z, 1e-9);
    }
    EXPECT_GT(ground(glm::dvec2(hill.presets[0].eye)), 10) << "the touchdown view stands on the hill's flank";
    EXPECT_NEAR(flightCamera(hill).eye.z, hill.presets[0].eye.z, 1e-9);
    // Straight down for a minute at 20 m/s: it stops on the ground, where the hill is.
    FlightKeys down;
    down.down = true;
    for (int i = 0; i < 60; ++i) advanceFlight(hill, down, 1.0);
    const double under = ground(glm::dvec2(hill.eye));
    EXPECT_GT(under, 10);
    EXPECT_NEAR(hill.eye.z, under + kEyeHeightFloor, 1e-9);
    // Playback runs the lifted path: mid-approach the eye is as high over the ground as
    // over the plane.
    applyFlightCommand(hill, FlightCommand::TogglePlayback);
    applyFlightCommand(plane, FlightCommand::TogglePlayback);
    advanceFlight(hill, {}, 130);
    advanceFlight(plane, {}, 130);
    EXPECT_GT(ground(glm::dvec2(hill.eye)), 2) << "over the hill's foot";
    EXPECT_NEAR(hill.eye.z - ground(glm::dvec2(hill.eye)), plane.eye.z, 1.0);
}
