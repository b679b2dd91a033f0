// Wall-clock time of the phases of scene preparation (curves, each pyramid level's
// stand-ins, grid and overfull cells, the GPU images), for `tarmac info` and timing runs.
#pragma once
#include <chrono>
#include <string>
#include <vector>

namespace tarmac {

struct PhaseTime {
    std::string name;
    double ms = 0;
};

// Records the time since the last mark (or construction) under a name.
class PhaseClock {
public:
    explicit PhaseClock(std::vector<PhaseTime>& out) : out_(out), last_(std::chrono::steady_clock::now()) {}
    void mark(std::string name) {
        auto now = std::chrono::steady_clock::now();
        out_.push_back({std::move(name), std::chrono::duration<double, std::milli>(now - last_).count()});
        last_ = now;
    }

private:
    std::vector<PhaseTime>& out_;
    std::chrono::steady_clock::time_point last_;
};

} // namespace tarmac
