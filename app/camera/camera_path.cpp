#include "camera/camera_path.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <fstream>
#include <sstream>

#include "scene/atomic_file.h"
#include "scene/values.h"

namespace tarmac {

namespace {

// Tangent at key i (per second) from its neighbours' values.
template <typename T, typename Get> T tangent(const std::vector<Keyframe>& k, size_t i, Get get) {
    size_t a = i > 0 ? i - 1 : i, b = i + 1 < k.size() ? i + 1 : i;
    if (a == b) return T(0);
    return (get(k[b]) - get(k[a])) / (k[b].time - k[a].time);
}

template <typename T> T hermite(T p0, T m0, T p1, T m1, double h, double s) {
    double s2 = s * s, s3 = s2 * s;
    return (2 * s3 - 3 * s2 + 1) * p0 + (s3 - 2 * s2 + s) * h * m0 + (-2 * s3 + 3 * s2) * p1 + (s3 - s2) * h * m1;
}

// Runway to land on: the scene's first, else the long axis of its bounds.
void runwayOf(const Scene& scene, glm::dvec2& threshold, glm::dvec2& dir, double& length) {
    glm::dvec2 a, b;
    if (!scene.runways.empty()) {
        a = scene.runways[0].threshold1, b = scene.runways[0].threshold2;
    } else {
        glm::dvec2 lo, hi;
        sceneBounds(scene, lo, hi);
        glm::dvec2 c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
        bool alongX = e.x >= e.y;
        glm::dvec2 axis = alongX ? glm::dvec2(std::max(e.x, 50.0), 0) : glm::dvec2(0, std::max(e.y, 50.0));
        a = c - axis, b = c + axis;
    }
    threshold = a;
    length = std::max(1.0, glm::length(b - a));
    dir = (b - a) / length;
}

} // namespace

Camera evaluatePath(const CameraPath& path, double time, double eyeFloor) {
    const std::vector<Keyframe>& k = path.keys;
    if (k.empty()) return Camera{};
    if (time <= k.front().time || k.size() == 1) return k.front().camera;
    if (time >= k.back().time) return k.back().camera;
    size_t i = size_t(std::upper_bound(k.begin(), k.end(), time, [](double t, const Keyframe& f) { return t < f.time; }) -
                      k.begin()) - 1;
    double h = k[i + 1].time - k[i].time, s = (time - k[i].time) / h;
    auto eye = [](const Keyframe& f) { return f.camera.eye; };
    auto target = [](const Keyframe& f) { return f.camera.target; };
    auto fov = [](const Keyframe& f) { return f.camera.fovDeg; };
    Camera c;
    c.eye = hermite(k[i].camera.eye, tangent<glm::dvec3>(k, i, eye), k[i + 1].camera.eye, tangent<glm::dvec3>(k, i + 1, eye), h, s);
    c.target = hermite(k[i].camera.target, tangent<glm::dvec3>(k, i, target), k[i + 1].camera.target,
                       tangent<glm::dvec3>(k, i + 1, target), h, s);
    c.fovDeg = std::clamp(hermite(k[i].camera.fovDeg, tangent<double>(k, i, fov), k[i + 1].camera.fovDeg,
                                  tangent<double>(k, i + 1, fov), h, s),
                          1.0, 170.0);
    c.eye.z = std::max(c.eye.z, eyeFloor);
    if (glm::length(c.target - c.eye) < 1e-3) c.target = c.eye + glm::dvec3(1, 0, -0.1);
    return c;
}

CameraPath approachPath(const Scene& scene) {
    glm::dvec2 t, d;
    double length;
    runwayOf(scene, t, d, length);
    const double slope = std::tan(3.0 * M_PI / 180), cockpit = 3.0; // eye above the wheels
    const double aim = std::min(300.0, 0.15 * length);               // aiming point past the threshold
    const double touchdown = aim + 150, rollEnd = std::min(touchdown + 1400, 0.9 * length - 100);
    struct Station {
        double x, wheels, speed; // along the runway from the threshold; wheel height (-1: on the glide slope); m/s
    };
    const double glide = -1;
    std::vector<Station> stations = {{-10000, glide, 75}, {-6000, glide, 75}, {-3000, glide, 72}, {-1500, glide, 70},
                                     {-600, glide, 70},   {0, glide, 69},     {aim - 80, 5.0, 68}, {aim + 40, 1.5, 67},
                                     {touchdown, 0, 66},  {touchdown + 300, 0, 50}, {touchdown + 800, 0, 25},
                                     {rollEnd, 0, 10}, {rollEnd + 100, 0, 10}};
    CameraPath p;
    p.name = "approach";
    double time = 0;
    for (size_t i = 0; i < stations.size(); ++i) {
        Station s = stations[i];
        if (i > 0) time += (s.x - stations[i - 1].x) / (0.5 * (s.speed + stations[i - 1].speed));
        double wheels = s.wheels == glide ? (aim - s.x) * slope : s.wheels;
        // Look at the aiming point from afar, then further ahead as it comes near.
        double lookAt = std::max(aim, s.x + 900);
        Camera c;
        c.eye = glm::dvec3(t + d * s.x, wheels + cockpit);
        c.target = glm::dvec3(t + d * lookAt, 0);
        c.fovDeg = 45;
        p.keys.push_back({time, c});
    }
    return p;
}

CameraPath taxiPath(const Scene& scene) {
    std::vector<glm::dvec2> route = scene.taxiRoute;
    if (route.size() < 2) {
        glm::dvec2 lo, hi;
        sceneBounds(scene, lo, hi);
        glm::dvec2 c = 0.5 * (lo + hi);
        route = {glm::dvec2(lo.x, c.y), c, glm::dvec2(c.x, hi.y)};
    }
    // Resample the route every 10 m so the interpolation follows its curves.
    std::vector<glm::dvec2> pts{route.front()};
    for (size_t i = 1; i < route.size(); ++i) {
        double len = glm::length(route[i] - route[i - 1]);
        int n = std::max(1, int(std::ceil(len / 10)));
        for (int k = 1; k <= n; ++k) pts.push_back(glm::mix(route[i - 1], route[i], double(k) / n));
    }
    std::vector<double> arc{0};
    for (size_t i = 1; i < pts.size(); ++i) arc.push_back(arc.back() + glm::length(pts[i] - pts[i - 1]));
    auto at = [&](double s) {
        s = std::clamp(s, 0.0, arc.back());
        size_t i = size_t(std::upper_bound(arc.begin(), arc.end(), s) - arc.begin());
        i = std::clamp<size_t>(i, 1, pts.size() - 1);
        double f = (s - arc[i - 1]) / std::max(1e-9, arc[i] - arc[i - 1]);
        return glm::mix(pts[i - 1], pts[i], f);
    };
    CameraPath p;
    p.name = "taxi";
    const double speed = 8, eyeHeight = 4, lead = 40;
    for (double s = 0; s < arc.back() + 5; s += 10) {
        double sc = std::min(s, arc.back());
        Camera c;
        c.eye = glm::dvec3(at(sc), eyeHeight);
        c.target = glm::dvec3(at(sc + lead), 0);
        if (sc + lead > arc.back()) // at the stand: keep looking the way we came in
            c.target = glm::dvec3(at(arc.back()) + glm::normalize(at(arc.back()) - at(arc.back() - 1)) * lead, 0);
        c.fovDeg = 50;
        p.keys.push_back({sc / speed, c});
        if (sc == arc.back()) break;
    }
    return p;
}

CameraPath pathByName(const std::string& nameOrFile, const Scene& scene) {
    if (nameOrFile == "approach") return approachPath(scene);
    if (nameOrFile == "taxi") return taxiPath(scene);
    if (nameOrFile.find('/') == std::string::npos && nameOrFile.find('.') == std::string::npos)
        throw InputError("--path: unknown path '" + nameOrFile + "' (built in: approach, taxi; or a path file)");
    return readPathFile(nameOrFile);
}

CameraPath readPathFile(const std::string& file) {
    std::ifstream in(file);
    if (!in) throw InputError(file + ": cannot open path file");
    CameraPath p;
    p.name = file;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        size_t first = line.find_first_not_of(" \t");
        if (first == std::string::npos || line[first] == '#') continue;
        std::istringstream fields(line);
        std::string t, eye, target, fov;
        fields >> t >> eye >> target >> fov;
        std::string where = file + ":" + std::to_string(number);
        std::string rest;
        if (t.empty() || eye.empty() || target.empty() || (fields >> rest))
            throw InputError(where + ": expected TIME EX,EY,EZ TX,TY,TZ [FOV]");
        Keyframe k;
        k.time = parseNumber(where + ": time", t);
        k.camera.eye = parseVec3(where + ": eye", eye);
        k.camera.target = parseVec3(where + ": target", target);
        if (!fov.empty()) k.camera.fovDeg = parseNumber(where + ": fov", fov);
        try {
            validateCamera(k.camera);
        } catch (const InputError& e) {
            throw InputError(where + ": " + e.what());
        }
        if (!p.keys.empty() && !(k.time > p.keys.back().time)) throw InputError(where + ": times must increase");
        p.keys.push_back(k);
    }
    if (p.keys.empty()) throw InputError(file + ": the path file has no keyframes");
    return p;
}

void writePathFile(const std::string& path, const CameraPath& p) {
    std::ostringstream out;
    out.precision(17);
    out << "# tarmac camera path: TIME EX,EY,EZ TX,TY,TZ FOV\n";
    for (const Keyframe& k : p.keys)
        out << k.time << " " << k.camera.eye.x << "," << k.camera.eye.y << "," << k.camera.eye.z << " " << k.camera.target.x
            << "," << k.camera.target.y << "," << k.camera.target.z << " " << k.camera.fovDeg << "\n";
    std::string text = out.str();
    writeFileAtomically(path, [&](FILE* f, std::string&) { return std::fwrite(text.data(), 1, text.size(), f) == text.size(); });
}

double pathEyeFloor(const GroundHeight& ground) { return ground ? -std::numeric_limits<double>::infinity() : kEyeHeightFloor; }

void liftCamera(Camera& c, const GroundHeight& ground) {
    if (!ground) return;
    c.eye.z += ground(glm::dvec2(c.eye));
    c.target.z += ground(glm::dvec2(c.target));
}

namespace {
// Distance of the eye past the runway's first threshold, along the runway.
double pastThreshold(const Scene& scene, const Camera& c) {
    glm::dvec2 a = scene.runways.empty() ? glm::dvec2(0) : scene.runways[0].threshold1;
    glm::dvec2 b = scene.runways.empty() ? glm::dvec2(1, 0) : scene.runways[0].threshold2;
    return glm::dot(glm::dvec2(c.eye) - a, glm::normalize(b - a));
}
} // namespace

Camera approachCameraAt(const Scene& scene, double beforeThreshold, double fovDeg) {
    CameraPath path = approachPath(scene);
    // The eye moves forward monotonically along the runway: bisect the path's time.
    double lo = path.keys.front().time, hi = path.keys.back().time;
    for (int i = 0; i < 100; ++i) {
        double mid = 0.5 * (lo + hi);
        if (pastThreshold(scene, evaluatePath(path, mid)) < -beforeThreshold) lo = mid;
        else hi = mid;
    }
    Camera c = evaluatePath(path, 0.5 * (lo + hi));
    c.fovDeg = fovDeg;
    return c;
}

} // namespace tarmac
