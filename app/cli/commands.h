// The subcommands. Each returns the process exit code; InputError escapes to main (2).
#pragma once
#include <string>
#include <vector>

namespace tarmac {

int runRender(const std::vector<std::string>& args);
int runInfo(const std::vector<std::string>& args);
int runView(const std::vector<std::string>& args);
int runDemo(const std::vector<std::string>& args);
int runConvert(const std::vector<std::string>& args);
int runBench(const std::vector<std::string>& args);
int runCompare(const std::vector<std::string>& args);

} // namespace tarmac
