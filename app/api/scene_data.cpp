// The public API's scenes: loading, building from the host's polylines, preparation.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <cmath>
#include <thread>

#include "airport/apt_scene.h"
#include "airport/builtin_scene.h"
#include "api/bridge.h"
#include "render/view.h"
#include "scene/gltf_loader.h"

namespace tarmac {

namespace {

bool hasExtension(const std::string& path, const char* ext) {
    size_t n = std::strlen(ext);
    if (path.size() < n) return false;
    std::string tail = path.substr(path.size() - n);
    for (char& c : tail) c = char(std::tolower((unsigned char)c));
    return tail == ext;
}

const SceneData::Impl& implOf(const SceneData& s) {
    if (!s.impl) throw InputError("an empty SceneData (use SceneData::load, defaultAirport or fromPolylines)");
    return *s.impl;
}

Matrix toMatrix(const glm::dmat4& m) {
    Matrix out;
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) out[size_t(4 * c + r)] = m[c][r];
    return out;
}

} // namespace

SceneData wrapScene(Scene scene) {
    auto impl = std::make_shared<SceneData::Impl>();
    impl->scene = std::move(scene);
    SceneData out;
    out.impl = std::move(impl);
    return out;
}

const Scene& sceneOf(const SceneData& s) { return implOf(s).scene; }

const PreparedScene& preparedOf(const ReadyScene& r) {
    if (!r.impl) throw InputError("an empty ReadyScene (use prepareScene)");
    return r.impl->prepared;
}

SceneData SceneData::load(const std::string& path, const std::string& airport) {
    if (hasExtension(path, ".dat")) {
        if (airport.empty()) throw InputError(path + ": an apt.dat file holds many airports: name one with --airport ICAO");
        AptImport imp = importAptDat(path, airport);
        auto impl = std::make_shared<Impl>();
        impl->importSummary = tarmac::importSummary(imp);
        impl->datum.known = imp.datumSource != "none";
        impl->datum.latitudeDeg = imp.frame.datum().x;
        impl->datum.longitudeDeg = imp.frame.datum().y;
        impl->datum.source = imp.datumSource;
        impl->scene = std::move(imp.scene);
        SceneData out;
        out.impl = std::move(impl);
        return out;
    }
    if (!airport.empty()) throw InputError("--airport is for apt.dat files (FILE.dat)");
    if (!hasExtension(path, ".gltf") && !hasExtension(path, ".glb"))
        throw InputError(path + ": only .gltf, .glb and .dat scenes are read");
    return wrapScene(loadGltf(path));
}

SceneData SceneData::defaultAirport() { return wrapScene(builtinScene()); }

SceneData SceneData::fromPolylines(const std::vector<Polyline>& lines, const std::string& name) {
    Scene scene;
    scene.source = name;
    for (size_t i = 0; i < lines.size(); ++i) {
        const Polyline& l = lines[i];
        const LineStyle& st = l.style;
        std::string what = name + ": polyline " + std::to_string(i) + (l.name.empty() ? "" : " '" + l.name + "'");
        if (!(st.width > 0 && st.width <= 100)) throw InputError(what + ": width must be above 0 and at most 100 m");
        if (st.lines < 1 || st.lines > kMaxParallelLines)
            throw InputError(what + ": lines must be 1 to " + std::to_string(kMaxParallelLines));
        if (!(st.dashOn >= 0 && st.dashOff >= 0 && std::isfinite(st.dashOn + st.dashOff)) || (st.dashOn > 0) != (st.dashOff > 0))
            throw InputError(what + ": dashes need both dashOn and dashOff above 0 (or both 0)");
        if (st.lines > 1 && !(st.spacing >= st.width)) throw InputError(what + ": spacing must be at least the width");
        for (float c : st.color)
            if (!(c >= 0 && c <= 1)) throw InputError(what + ": colour components must be 0 to 1");
        Marking m;
        m.name = l.name.empty() ? what : l.name;
        for (const auto& p : l.points) m.points.emplace_back(p[0], p[1]);
        m.closed = l.closed;
        m.smooth = st.smooth;
        m.width = st.width;
        m.cap = st.cap == LineCap::Butt ? Cap::Butt : Cap::Round;
        m.color = glm::vec4(st.color[0], st.color[1], st.color[2], st.color[3]);
        m.dashOn = st.dashOn;
        m.dashOff = st.dashOff;
        m.lines = st.lines;
        m.spacing = st.spacing;
        scene.markings.push_back(std::move(m));
    }
    validateScene(scene);
    return wrapScene(std::move(scene));
}

size_t SceneData::markingCount() const { return implOf(*this).scene.markings.size(); }
GeodeticDatum SceneData::datum() const { return implOf(*this).datum; }
std::string SceneData::importSummary() const { return implOf(*this).importSummary; }
std::array<float, 3> SceneData::skyColor() const {
    glm::vec3 c = implOf(*this).scene.skyColor;
    return {c.x, c.y, c.z};
}
std::array<float, 3> SceneData::groundColor() const {
    glm::vec3 c = implOf(*this).scene.groundColor;
    return {c.x, c.y, c.z};
}

size_t ReadyScene::segmentCount() const { return preparedOf(*this).segments.size(); }
double ReadyScene::prepareMs() const { return preparedOf(*this).prepareMs; }

ReadyScene prepareScene(const SceneData& scene, const PrepareOptions& options) {
    GridOptions g;
    g.cellSize = options.cellSize;
    g.filterMargin = options.filterMargin;
    g.splitDenseCells = options.splitDenseCells;
    g.overlapShares = options.overlapShares;
    if (!(g.cellSize == 0 || g.cellSize >= 0.01)) throw InputError("cell size: must be at least 0.01 m");
    if (!(g.filterMargin >= 0 && g.filterMargin <= 1000)) throw InputError("filter margin: must be 0 to 1000 m");
    auto impl = std::make_shared<ReadyScene::Impl>();
    impl->prepared = prepareScene(sceneOf(scene), g);
    ReadyScene out;
    out.impl = std::move(impl);
    return out;
}

std::future<ReadyScene> prepareSceneAsync(SceneData scene, PrepareOptions options) {
    return std::async(std::launch::async, [scene = std::move(scene), options] { return prepareScene(scene, options); });
}

Matrix lookAt(const std::array<double, 3>& eye, const std::array<double, 3>& target) {
    Camera cam;
    cam.eye = {eye[0], eye[1], eye[2]};
    cam.target = {target[0], target[1], target[2]};
    validateCamera(cam);
    return toMatrix(lookAtView(cam));
}

Matrix frustum(double leftDeg, double rightDeg, double bottomDeg, double topDeg, double near, bool reversedDepth) {
    for (double a : {leftDeg, rightDeg, bottomDeg, topDeg})
        if (!(a > -89.9 && a < 89.9)) throw InputError("frustum: edge angles must lie within +-89.9 degrees");
    if (!(leftDeg < rightDeg && bottomDeg < topDeg)) throw InputError("frustum: needs left < right and bottom < top");
    if (!(near > 0 && std::isfinite(near))) throw InputError("frustum: the near plane must be above 0");
    auto t = [](double deg) { return std::tan(glm::radians(deg)); };
    return toMatrix(frustumProjection(t(leftDeg), t(rightDeg), t(bottomDeg), t(topDeg), near, reversedDepth));
}

Matrix perspective(double fovYDeg, double aspect, double near, bool reversedDepth) {
    if (!(fovYDeg > 0 && fovYDeg <= 179)) throw InputError("perspective: the field of view must be above 0 and at most 179 degrees");
    if (!(aspect > 0 && std::isfinite(aspect))) throw InputError("perspective: the aspect must be above 0");
    double t = std::tan(glm::radians(fovYDeg) / 2);
    if (!(near > 0 && std::isfinite(near))) throw InputError("perspective: the near plane must be above 0");
    return toMatrix(frustumProjection(-t * aspect, t * aspect, -t, t, near, reversedDepth));
}

std::array<float, 2> sampleZeroPosition(VkSampleCountFlagBits samples) {
    // The Vulkan specification's standard sample locations ("Multisampling"), sample 0.
    switch (samples) {
    case VK_SAMPLE_COUNT_1_BIT: return {0.5f, 0.5f};
    case VK_SAMPLE_COUNT_2_BIT: return {0.75f, 0.75f};
    case VK_SAMPLE_COUNT_4_BIT: return {0.375f, 0.125f};
    case VK_SAMPLE_COUNT_8_BIT: return {0.5625f, 0.3125f};
    default: throw InputError("sampleZeroPosition: " + std::to_string(samples) + " samples are not 1, 2, 4 or 8");
    }
}

} // namespace tarmac
