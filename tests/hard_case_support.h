// Helpers for the hard-case render tests (issue 8's last section): render a scene with
// build/tarmac as coverage and as colour, check that no pixel is NaN or Inf, and compare
// the coverage with the CPU reference.
#pragma once
#include <glm/glm.hpp>
#include <string>
#include <vector>

#include "camera/camera.h"
#include "scene/image_io.h"

namespace tarmac::test {

// Ground points (world x, y; z = 0) as glTF positions (Y up: world (x, y, 0) is (x, 0, -y)).
std::vector<float> gltfGround(const std::vector<glm::dvec2>& points);
// Ground directions (world x, y) as glTF NORMAL vectors.
std::vector<float> gltfNormals(const std::vector<glm::dvec2>& normals);

struct Rendered {
    PngImage coverage, colour;
    std::vector<double> reference; // the CPU reference's coverage of the same view
    double seconds = 0;            // wall time of the coverage render
};

// Writes `gltf` (JSON text) as NAME.gltf, renders it (coverage, then colour) and computes
// the reference. Fails the test on a non-zero exit, a validation error, or a colour pixel
// outside every mix of sky, ground and the marking colours (a NaN or Inf coverage ends up
// there: black, or a channel past the markings'). `prefix` goes before the program,
// `extraArgs` after its own arguments (--method seed).
Rendered renderHardCase(const std::string& name, const std::string& gltf, const Camera& cam, int width, int height,
                        const std::string& prefix = "", const std::vector<std::string>& extraArgs = {});

struct CoverageFigures {
    size_t active = 0;
    size_t referencePixels = 0; // pixels the reference covers at all
    double mean = 0, p99 = 0, max = 0, ink = 1;
};
CoverageFigures compareWithReference(const Rendered& r, const std::string& name);

// The bounds of the near-field accuracy tests: the reference covers at least
// `referencePixels` pixels (two empty images would match with mean 0 and ink 1), mean
// |error|, p99, ink within 2%. With referencePixels 0 the view must show no marking in
// either image. The tests state about 90% of what the reference covered when written.
void expectMatchesReference(const Rendered& r, const std::string& name, size_t referencePixels, double maxMean = 0.01,
                            double maxP99 = 0.1, double inkTolerance = 0.02);

std::string cameraArgument(glm::dvec3 v);

} // namespace tarmac::test
