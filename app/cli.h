// Command-line parsing: `--name value` and `--name=value` alike (values may start with
// '-', so `--eye -5,0,3` works), positional arguments, and typed value parsers that
// throw InputError naming the option.
#pragma once
#include <glm/glm.hpp>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene.h"

namespace tarmac {

struct OptionSpec {
    std::set<std::string> withValue; // options that take a value
    std::set<std::string> flags;     // options that do not
};

struct ParsedArgs {
    std::map<std::string, std::string> values;
    std::set<std::string> flags;
    std::vector<std::string> positional;

    bool has(const std::string& name) const { return values.count(name) || flags.count(name); }
    std::optional<std::string> value(const std::string& name) const;
};

// Throws InputError on an unknown option or a missing value.
ParsedArgs parseArgs(const std::vector<std::string>& args, const OptionSpec& spec);

glm::dvec3 parseVec3(const std::string& option, const std::string& text);
double parseNumber(const std::string& option, const std::string& text);
int parseCount(const std::string& option, const std::string& text, int lo, int hi);
glm::uvec2 parseSize(const std::string& option, const std::string& text);

} // namespace tarmac
