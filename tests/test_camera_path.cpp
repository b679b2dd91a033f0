// Camera path interpolation: continuity, exact endpoints, the eye height floor; the
// built-in paths against the default airport; the path file format.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "airport/builtin_scene.h"
#include "camera/camera_path.h"
#include "test_support.h"

using namespace tarmac;

namespace {

double maxJump(const CameraPath& p, double dt, bool derivative) {
    double worst = 0;
    auto at = [&](double t) { return evaluatePath(p, t).eye; };
    for (double t = p.keys.front().time + 2 * dt; t < p.keys.back().time - 2 * dt; t += dt) {
        glm::dvec3 a = derivative ? (at(t) - at(t - dt)) / dt : at(t - dt), b = derivative ? (at(t + dt) - at(t)) / dt : at(t);
        worst = std::max(worst, glm::length(b - a));
    }
    return worst;
}

} // namespace

TEST(CameraPath, EndpointsAndKeyframesAreExact) {
    CameraPath p;
    p.keys = {{0, {{0, 0, 10}, {100, 0, 0}, 45}}, {2, {{50, 10, 20}, {150, 0, 0}, 40}}, {5, {{60, 80, 5}, {60, 200, 0}, 60}}};
    for (const Keyframe& k : p.keys) {
        Camera c = evaluatePath(p, k.time);
        EXPECT_EQ(c.eye, k.camera.eye);
        EXPECT_EQ(c.target, k.camera.target);
        EXPECT_DOUBLE_EQ(c.fovDeg, k.camera.fovDeg);
    }
    EXPECT_EQ(evaluatePath(p, -3).eye, p.keys.front().camera.eye); // holds its ends
    EXPECT_EQ(evaluatePath(p, 99).eye, p.keys.back().camera.eye);
}

TEST(CameraPath, IsContinuousInValueAndVelocity) {
    for (const CameraPath& p : {approachPath(builtinScene()), taxiPath(builtinScene())}) {
        SCOPED_TRACE(p.name);
        // Position: no jump over 1 ms larger than 1 ms at the path's top speed (< 100 m/s).
        EXPECT_LT(maxJump(p, 1e-3, false), 0.1);
        // Velocity: C1, so its change over 1 ms stays small (no kink at keyframes).
        EXPECT_LT(maxJump(p, 1e-3, true), 0.2);
    }
}

TEST(CameraPath, EyeNeverBelowTheFloor) {
    CameraPath dive;
    dive.keys = {{0, {{0, 0, 30}, {100, 0, 0}, 45}}, {1, {{10, 0, 0.6}, {100, 0, 0}, 45}}, {2, {{20, 0, 30}, {100, 0, 0}, 45}}};
    double lowest = 1e9;
    for (double t = 0; t <= 2; t += 1e-3) lowest = std::min(lowest, evaluatePath(dive, t).eye.z);
    EXPECT_GE(lowest, kEyeHeightFloor); // the cubic overshoots below 0.6 m; the floor holds
    for (const CameraPath& p : {approachPath(builtinScene()), taxiPath(builtinScene())})
        for (double t = 0; t <= p.duration(); t += 0.05) {
            Camera c = evaluatePath(p, t);
            ASSERT_GE(c.eye.z, kEyeHeightFloor) << p.name << " at " << t;
            ASSERT_TRUE(std::isfinite(c.eye.x + c.eye.y + c.target.x + c.target.y + c.fovDeg));
        }
}

TEST(CameraPath, ApproachFliesTheGlideSlope) {
    Scene airport = builtinScene();
    CameraPath p = approachPath(airport);
    Camera start = evaluatePath(p, 0), end = evaluatePath(p, p.duration());
    EXPECT_NEAR(start.eye.x, -1500 - 10000, 1e-6);                     // 10 km before threshold 09
    EXPECT_NEAR(std::atan2(start.eye.z - 3, 10300) * 180 / M_PI, 3.0, 0.01); // 3 degrees to the aiming point
    EXPECT_NEAR(end.eye.z, 3.0, 1e-9);                                 // rolling out on the wheels
    // Speed at the end: taxi speed (finite difference over the last second).
    double v = glm::length(evaluatePath(p, p.duration()).eye - evaluatePath(p, p.duration() - 0.5).eye) / 0.5;
    EXPECT_LT(v, 15);
    EXPECT_GT(p.duration(), 100);
}

TEST(CameraPath, TaxiFollowsTheRouteToTheStand) {
    Scene airport = builtinScene();
    CameraPath p = taxiPath(airport);
    Camera end = evaluatePath(p, p.duration());
    EXPECT_LT(glm::length(glm::dvec2(end.eye) - airport.taxiRoute.back()), 1e-6);
    EXPECT_LT(glm::length(glm::dvec2(evaluatePath(p, 0).eye) - airport.taxiRoute.front()), 1e-6);
}

TEST(CameraPath, FileRoundTripAndErrors) {
    std::string dir = test::outputDir("paths");
    CameraPath p = approachPath(builtinScene());
    writePathFile(dir + "/a.path", p);
    CameraPath back = readPathFile(dir + "/a.path");
    ASSERT_EQ(back.keys.size(), p.keys.size());
    for (size_t i = 0; i < p.keys.size(); ++i) EXPECT_LT(glm::length(back.keys[i].camera.eye - p.keys[i].camera.eye), 1e-9);
    auto bad = [&](const std::string& text, const std::string& mention) {
        std::ofstream(dir + "/bad.path") << text;
        try {
            readPathFile(dir + "/bad.path");
            ADD_FAILURE() << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(mention), std::string::npos) << e.what();
        }
    };
    bad("0 1,2,3 4,5,6\n0 1,2,3 4,5,7\n", "bad.path:2: times must increase");
    bad("0 1,2 4,5,6\n", "bad.path:1");
    bad("# only a comment\n", "no keyframes");
    bad("0 1,2,3 1,2,3\n", "same point");
    EXPECT_THROW(pathByName("loop-de-loop", builtinScene()), InputError);
}
