// Progress of a long run on stderr: a bar redrawn in place on a terminal, a line every
// tenth of the way otherwise (logs, CI).
#pragma once
#include <string>

namespace tarmac {

// `done` of `total` units (frames, measurements) after `elapsed` seconds; `what` names the
// unit and may carry the current step ("runs  tarmac at approach 1000 m"). With
// `showRate` the units per second go beside it (frames per second for a frame sequence).
void printProgress(int done, int total, double elapsed, const std::string& what, bool showRate = false);

} // namespace tarmac
