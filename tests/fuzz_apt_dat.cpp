// libFuzzer target: any bytes read as an apt.dat file (its first airport, or "TEST")
// and built into a scene either import or are refused with an InputError; a crash, a
// sanitizer report, a hang or any other exception is a bug.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "airport/apt_dat.h"
#include "airport/apt_scene.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    std::string text(reinterpret_cast<const char*>(data), size);
    try {
        std::string icao = "TEST";
        {
            std::istringstream in(text);
            std::vector<std::string> codes = tarmac::aptDatAirports(in, "fuzz-input");
            if (!codes.empty()) icao = codes.front();
        }
        std::istringstream in(text);
        tarmac::buildAptScene(tarmac::readAptDat(in, "fuzz-input", icao), "fuzz-input");
    } catch (const tarmac::InputError&) {
    }
    return 0;
}
