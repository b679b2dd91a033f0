// The shared per-segment evaluation (shaders/segment_eval.h) compiled for the CPU in
// float (what the shader computes) and in double (to measure float's error).
#pragma once
#include <cmath>
#include <glm/glm.hpp>

#include "layout.h"

#define TM_FN inline

namespace tarmac::eval32 {
using tm_real = float;
using tm_real2 = glm::vec2;
using gpu::kSegButtEnd;
using gpu::kSegButtStart;
using gpu::kSegRoundEnd;
using gpu::kSegRoundStart;
using gpu::uint;
using glm::clamp;
using std::floor;
using glm::dot;
using glm::length;
using glm::max;
using glm::min;
using glm::normalize;
using std::abs;
using std::sqrt;
using std::cos;
using std::sin;
#include "segment_eval.h"
} // namespace tarmac::eval32

namespace tarmac::eval64 {
using tm_real = double;
using tm_real2 = glm::dvec2;
using gpu::kSegButtEnd;
using gpu::kSegButtStart;
using gpu::kSegRoundEnd;
using gpu::kSegRoundStart;
using gpu::uint;
using glm::clamp;
using std::floor;
using glm::dot;
using glm::length;
using glm::max;
using glm::min;
using glm::normalize;
using std::abs;
using std::sqrt;
using std::cos;
using std::sin;
#include "segment_eval.h"
} // namespace tarmac::eval64
