#include "cli.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

namespace tarmac {

std::optional<std::string> ParsedArgs::value(const std::string& name) const {
    auto it = values.find(name);
    if (it == values.end()) return std::nullopt;
    return it->second;
}

ParsedArgs parseArgs(const std::vector<std::string>& args, const OptionSpec& spec) {
    ParsedArgs out;
    for (size_t i = 0; i < args.size(); ++i) {
        const std::string& a = args[i];
        if (a.size() < 3 || a.compare(0, 2, "--") != 0) {
            out.positional.push_back(a);
            continue;
        }
        size_t eq = a.find('=');
        std::string name = a.substr(0, eq);
        if (spec.flags.count(name)) {
            if (eq != std::string::npos) throw InputError(name + " takes no value");
            out.flags.insert(name);
        } else if (spec.withValue.count(name)) {
            if (eq != std::string::npos) out.values[name] = a.substr(eq + 1);
            else if (i + 1 < args.size()) out.values[name] = args[++i];
            else throw InputError(name + " needs a value");
        } else {
            throw InputError("unknown option " + name + " (see --help)");
        }
    }
    return out;
}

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
    return {unsigned(parseCount(option, text.substr(0, x), 1, 16384)),
            unsigned(parseCount(option, text.substr(x + 1), 1, 16384))};
}

} // namespace tarmac
