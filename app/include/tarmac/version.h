// tarmac's version, the same as the CMake package's (find_package(tarmac 0.3 CONFIG)).
#pragma once

#define TARMAC_VERSION_MAJOR 0
#define TARMAC_VERSION_MINOR 3
#define TARMAC_VERSION_PATCH 0
#define TARMAC_VERSION_STRING "0.3.0"
