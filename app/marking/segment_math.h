// The shared per-segment evaluation (shaders/segment_eval.h) compiled for the CPU in
// float (what the shader computes) and in double (to measure float's error).
#pragma once
#include <cmath>
#include <glm/glm.hpp>

#include "layout.h"

#define TM_FN inline

// What segment_eval.h needs beside tm_real and tm_real2, for both instantiations.
#define TM_EVAL_NAMES                                                                                           \
    using gpu::kSegButtEnd;                                                                                     \
    using gpu::kSegButtStart;                                                                                   \
    using gpu::kSegRoundEnd;                                                                                    \
    using gpu::kSegRoundStart;                                                                                  \
    using gpu::kSharpHalfTurn;                                                                                  \
    using gpu::uint;                                                                                            \
    using glm::clamp;                                                                                           \
    using glm::dot;                                                                                             \
    using glm::length;                                                                                          \
    using glm::max;                                                                                             \
    using glm::min;                                                                                             \
    using glm::mix;                                                                                             \
    using glm::smoothstep;                                                                                      \
    using glm::normalize;                                                                                       \
    using std::abs;                                                                                             \
    using std::cos;                                                                                             \
    using std::floor;                                                                                           \
    using std::sin;                                                                                             \
    using std::sqrt;

namespace tarmac::eval32 {
using tm_real = float;
using tm_real2 = glm::vec2;
TM_EVAL_NAMES
#include "segment_eval.h"
} // namespace tarmac::eval32

namespace tarmac::eval64 {
using tm_real = double;
using tm_real2 = glm::dvec2;
TM_EVAL_NAMES
#include "segment_eval.h"
} // namespace tarmac::eval64

#undef TM_EVAL_NAMES
