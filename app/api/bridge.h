// What tarmac's own hosts (the command line, its bench and tests) read of a scene beyond
// the public API: the scene model itself, for cameras, the CPU reference and reports.
// Not installed; nothing here reaches the renderer.
#pragma once
#include "marking/prepared_scene.h"
#include "scene/scene.h"
#include "tarmac/tarmac.h"

namespace tarmac {

struct SceneData::Impl {
    Scene scene;
    GeodeticDatum datum;
    std::string importSummary;
};

struct ReadyScene::Impl {
    PreparedScene prepared;
};

SceneData wrapScene(Scene scene);
const Scene& sceneOf(const SceneData& s);
const PreparedScene& preparedOf(const ReadyScene& r);

} // namespace tarmac
