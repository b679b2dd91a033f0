// What each segment paints that no later marking paints over. Far away the marking pass
// adds the coverages of the markings under a footprint (the sum model), which counts
// twice the ground two markings share: a taxi line crossing another, two lines meeting
// at a node with round ends, a line over a runway's edge. In file order the later
// marking shows there (a layer), so far away the earlier one must add only the ink it
// shows: its segments' farShare, measured once here and applied by the pass in
// proportion to how far it uses the sum model (markings.frag).
#pragma once
#include <vector>

#include "marking/curve.h"
#include "scene/scene.h"

namespace tarmac {

// Beyond this many candidate pairs (a dense synthetic scene, not an airport: the test
// airports have 28-2,327) the shares are not measured, which would take seconds.
constexpr size_t kMaxOverlapPairs = 40000;

struct OverlapStats {
    size_t segments = 0;  // with later candidates near them
    size_t pairs = 0;     // (segment, later candidate) pairs whose rectangles meet
    bool measured = true; // false: over kMaxOverlapPairs (then segments and pairs are
                          // not counted), every share left at 1
};

// Sets every segment's farShare: one minus the fraction of its ink that later markings
// hide, each by its opacity (a core lies on its own rim and hides nothing for it: the pass
// counts a core's colour, not its area). Measured over squares along the segment,
// subdivided where edges cross them down to the thinnest stroke's half width; a square
// wholly inside the segment or a later marking is exact, and in a smallest square that
// edges of both still cross their coverages count as independent (a crossing's corner),
// or as one edge where they are equal or complementary (a line drawn twice, strokes side
// by side). Each square's coverage comes from the shared evaluation (segment_eval.h).
OverlapStats shareOverlaps(const Scene& scene, std::vector<CurveSegment>& segs, unsigned threads);

} // namespace tarmac
