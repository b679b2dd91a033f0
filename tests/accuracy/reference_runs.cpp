#include "accuracy/reference_runs.h"

namespace tarmac::accuracy {

std::vector<std::vector<double>> referenceImages(const std::vector<Shot>& shots, const Scene& scene,
                                                 const std::vector<CurveSegment>& segs, int width, int height,
                                                 const ReferenceOptions& opt, std::vector<ReferenceStats>* stats) {
    std::vector<std::vector<double>> out;
    for (const Shot& s : shots) {
        ReferenceStats st;
        out.push_back(referenceCoverage(segs, scene, s.camera, width, height, opt, &st));
        if (stats) stats->push_back(st);
    }
    return out;
}

std::vector<ReferenceLayers> referenceLayerImages(const std::vector<Shot>& shots, const Scene& scene,
                                                  const std::vector<CurveSegment>& segs, int width, int height,
                                                  const ReferenceOptions& opt) {
    std::vector<ReferenceLayers> out;
    for (const Shot& s : shots) out.push_back(referenceLayers(segs, scene, s.camera, width, height, opt));
    return out;
}

} // namespace tarmac::accuracy
