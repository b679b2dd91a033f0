// The demo's approach as one video: the frames encoded with ffmpeg (a Debian package,
// run as a program: H.264 in MP4, what every player opens).
#pragma once
#include <string>

namespace tarmac {

// Encodes DIR/frame_*.png (in name order) at `fps` into OUT (written whole: encoded to a
// temporary name, then renamed). Throws std::runtime_error when ffmpeg is missing or fails.
void encodeVideo(const std::string& dir, const std::string& out, int fps);

} // namespace tarmac
