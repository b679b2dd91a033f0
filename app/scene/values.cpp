#include "scene/values.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <vector>

#include "scene/scene.h"

namespace tarmac {

double parseNumber(const std::string& option, const std::string& text) {
    const char* begin = text.c_str();
    char* end = nullptr;
    errno = 0;
    double v = std::strtod(begin, &end);
    if (text.empty() || end != begin + text.size() || errno == ERANGE || !std::isfinite(v))
        throw InputError(option + ": '" + text + "' is not a finite number");
    return v;
}

glm::dvec3 parseVec3(const std::string& option, const std::string& text) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) parts.push_back(p);
    if (parts.size() != 3 || text.back() == ',') throw InputError(option + ": expected X,Y,Z, got '" + text + "'");
    return {parseNumber(option, parts[0]), parseNumber(option, parts[1]), parseNumber(option, parts[2])};
}

int parseCount(const std::string& option, const std::string& text, int lo, int hi) {
    double v = parseNumber(option, text);
    if (v != std::floor(v) || v < lo || v > hi)
        throw InputError(option + ": expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
    return int(v);
}

glm::uvec2 parseSize(const std::string& option, const std::string& text) {
    size_t x = text.find('x');
    if (x == std::string::npos) throw InputError(option + ": expected WxH, got '" + text + "'");
    try {
        return {unsigned(parseCount(option, text.substr(0, x), 1, 16384)),
                unsigned(parseCount(option, text.substr(x + 1), 1, 16384))};
    } catch (const InputError&) {
        throw InputError(option + ": expected WxH, each a whole number from 1 to 16384, got '" + text + "'");
    }
}

} // namespace tarmac
