// Reference images for the harness and the tests, one per shot.
#pragma once
#include <vector>

#include "accuracy/frames.h"
#include "reference/reference.h"

namespace tarmac::accuracy {

// The reference's density (ReferenceOptions::scale) for flicker runs: their figure is a
// difference of nearly equal images, so it needs less noise than single frames do.
constexpr double kFlickerScale = 2;

// One image per shot; `stats`, when given, gets one entry per shot.
std::vector<std::vector<double>> referenceImages(const std::vector<Shot>& shots, const Scene& scene,
                                                 const std::vector<CurveSegment>& segs, int width, int height,
                                                 const ReferenceOptions& opt, std::vector<ReferenceStats>* stats = nullptr);

// The reference's layers (premultiplied colour and the union's coverage), one per shot.
std::vector<ReferenceLayers> referenceLayerImages(const std::vector<Shot>& shots, const Scene& scene,
                                                  const std::vector<CurveSegment>& segs, int width, int height,
                                                  const ReferenceOptions& opt);

} // namespace tarmac::accuracy
