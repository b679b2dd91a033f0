cmake_minimum_required(VERSION 3.25)
project(tarmac VERSION 0.3.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TARMAC_BUILD_TESTS "Build the test suite" ON)
option(TARMAC_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(TARMAC_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Vulkan REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
# The local tangent plane of an apt.dat airport (WGS84): GeographicLib's LocalCartesian.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# {sType} initialisers zero the rest on purpose, hence no -Wmissing-field-initializers.
set(TARMAC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers)

# The package's version is the header's (app/include/tarmac/version.h), which hosts read.
file(STRINGS app/include/tarmac/version.h header_version REGEX "TARMAC_VERSION_STRING")
if(NOT header_version MATCHES "\"${PROJECT_VERSION}\"")
  message(FATAL_ERROR "app/include/tarmac/version.h (${header_version}) differs from project() ${PROJECT_VERSION}")
endif()

option(TARMAC_BUILD_EXAMPLES "Build the example hosts (app/examples)" ON)

add_subdirectory(shaders)
add_subdirectory(app)

if(TARMAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
