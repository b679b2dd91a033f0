#include "bench/progress.h"

#include <unistd.h>

#include <cstdio>

namespace tarmac {

namespace {
std::string minutesSeconds(double s) {
    int t = int(s + 0.5);
    char buf[32];
    std::snprintf(buf, sizeof buf, "%d:%02d", t / 60, t % 60);
    return buf;
}
} // namespace

void printProgress(int done, int total, double elapsed, const std::string& what, bool showRate) {
    double rate = elapsed > 0 ? done / elapsed : 0;
    std::string left = rate > 0 ? minutesSeconds((total - done) / rate) + " left" : "";
    if (showRate && rate > 0) {
        char perSecond[48];
        std::snprintf(perSecond, sizeof perSecond, "%.2f per second  ", rate);
        left = perSecond + left;
    }
    if (isatty(STDERR_FILENO)) {
        int width = 30, filled = total ? done * width / total : width;
        // \033[K clears what a longer previous line left behind.
        std::fprintf(stderr, "\r[%s%s] %d/%d %s  %s\033[K", std::string(size_t(filled), '#').c_str(),
                     std::string(size_t(width - filled), '-').c_str(), done, total, what.c_str(), left.c_str());
        if (done == total) std::fprintf(stderr, "\n");
    } else if (done == total || total < 10 || done % (total / 10) == 0) {
        std::fprintf(stderr, "%d/%d %s  %s\n", done, total, what.c_str(), left.c_str());
    }
}

} // namespace tarmac
