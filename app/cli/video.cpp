#include "cli/video.h"

#include <spawn.h>
#include <sys/wait.h>

#include <filesystem>
#include <stdexcept>
#include <vector>

extern char** environ;

namespace tarmac {

void encodeVideo(const std::string& dir, const std::string& out, int fps) {
    const std::string part = out + ".part.mp4"; // ffmpeg picks the container by extension
    std::vector<std::string> args = {"ffmpeg", "-y", "-loglevel", "error", "-framerate", std::to_string(fps),
                                     "-pattern_type", "glob", "-i", dir + "/frame_*.png", "-c:v", "libx264",
                                     "-pix_fmt", "yuv420p", "-movflags", "+faststart", part};
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    pid_t pid;
    if (posix_spawnp(&pid, "ffmpeg", nullptr, nullptr, argv.data(), environ) != 0)
        throw std::runtime_error("cannot run ffmpeg to write " + out + " (apt-get install ffmpeg)");
    int status = 0;
    waitpid(pid, &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
        std::filesystem::remove(part);
        throw std::runtime_error(WIFEXITED(status) && WEXITSTATUS(status) == 127
                                     ? "ffmpeg is not installed (apt-get install ffmpeg): " + out + " not written"
                                     : "ffmpeg failed to encode " + out);
    }
    std::filesystem::rename(part, out);
}

} // namespace tarmac
