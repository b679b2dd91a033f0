// Command-line parsing: `--name value` and `--name=value` alike (values may start with
// '-', so `--eye -5,0,3` works) and positional arguments. The typed value parsers are in
// scene/values.h, shared with the text file formats.
#pragma once
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "scene/scene.h"
#include "scene/values.h"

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

} // namespace tarmac
