// Typed value parsers for the command line and the text file formats (camera paths):
// each throws InputError naming the option or the place in the file.
#pragma once
#include <glm/glm.hpp>
#include <string>

namespace tarmac {

glm::dvec3 parseVec3(const std::string& option, const std::string& text);
double parseNumber(const std::string& option, const std::string& text);
int parseCount(const std::string& option, const std::string& text, int lo, int hi);
glm::uvec2 parseSize(const std::string& option, const std::string& text);

} // namespace tarmac
