#include "apt_test_support.h"

#include <fstream>
#include <sstream>

#include "tarmac/errors.h"
#include "test_support.h"

namespace tarmac::apt_test {

std::string sharedFile() { return test::sourcePath("tests/data/apt/xplane_airports_test_apt.dat"); }

AptAirport read(const std::string& text, const std::string& icao) {
    std::istringstream in(text);
    return readAptDat(in, "test.dat", icao);
}

std::string refusal(const std::string& text) {
    try {
        buildAptScene(read(text), "test.dat");
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string airport(const std::string& rows) { return kHeader + "1 100 0 0 TEST Test field\n" + rows + "99\n"; }

std::vector<std::string> allCodes() {
    std::ifstream in(sharedFile(), std::ios::binary);
    return aptDatAirports(in, sharedFile());
}

std::map<std::string, RawCounts> rawCounts(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::map<std::string, RawCounts> out;
    std::string line, icao;
    int feature = 0;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        int code = -1;
        if (!(ls >> code)) continue;
        if (code == 1 || code == 16 || code == 17) {
            std::string skip;
            ls >> skip >> skip >> skip >> icao;
            feature = 0;
        } else if (code == 110 || code == 120 || code == 130) {
            feature = code;
            ++out[icao].features[code];
        } else if (code >= 111 && code <= 116) {
            ++out[icao].nodes[feature];
        } else {
            out[icao].runways += code == 100, out[icao].helipads += code == 102;
            feature = 0;
        }
    }
    return out;
}

void forEachSharedNodePair(const std::function<void(const AptImport&, const AptNode& p, const AptNode& q)>& visit) {
    for (const std::string& code : allCodes()) {
        AptAirport a = readAptDatFile(sharedFile(), code);
        AptImport imp = buildAptScene(a, "t");
        for (const AptFeature& feature : a.features)
            for (const AptChain& ch : feature.chains) {
                size_t n = ch.nodes.size();
                for (size_t i = 0; i < (ch.closed ? n : n - 1); ++i) visit(imp, ch.nodes[i], ch.nodes[(i + 1) % n]);
            }
    }
}

} // namespace tarmac::apt_test
