#include "cli/args.h"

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

} // namespace tarmac
