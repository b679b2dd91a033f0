cmake_minimum_required(VERSION 3.25)
project(tarmac LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(TARMAC_BUILD_TESTS "Build the test suite" ON)
option(TARMAC_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Vulkan REQUIRED)
find_package(TinyGLTF CONFIG REQUIRED)
find_package(PNG REQUIRED)
find_package(glfw3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# Shaders compile into the build tree as C headers (SPIR-V words) that the binary embeds,
# so build/tarmac runs from anywhere. --depfile makes edits to included headers rebuild.
set(SHADER_OUT ${CMAKE_BINARY_DIR}/generated/shaders)
file(MAKE_DIRECTORY ${SHADER_OUT})
set(SHADER_HEADERS)
foreach(src fullscreen.vert markings.frag background.frag ground.vert ground.frag overlay.vert overlay.frag)
  string(REPLACE "." "_" var ${src})
  set(out ${SHADER_OUT}/${src}.spv.h)
  add_custom_command(
    OUTPUT ${out}
    COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 -g0 --quiet
            -I${CMAKE_SOURCE_DIR}/shaders --vn spv_${var}
            --depfile ${out}.d -o ${out} ${CMAKE_SOURCE_DIR}/shaders/${src}
    DEPENDS ${CMAKE_SOURCE_DIR}/shaders/${src}
    DEPFILE ${out}.d
    COMMENT "glslangValidator ${src}"
    VERBATIM)
  list(APPEND SHADER_HEADERS ${out})
endforeach()
add_custom_target(tarmac_shaders DEPENDS ${SHADER_HEADERS})

# {sType} initialisers zero the rest on purpose, hence no -Wmissing-field-initializers.
set(TARMAC_WARNINGS -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
    -Wno-missing-field-initializers)

# Scene model and glTF writing: all the airport generator needs.
add_library(tarmac_scene STATIC
  app/atomic_file.cpp
  app/default_airport.cpp
  app/gltf_writer.cpp
  app/scene.cpp
  app/stroke_font.cpp)
target_include_directories(tarmac_scene PUBLIC app shaders)
target_link_libraries(tarmac_scene PUBLIC TinyGLTF::TinyGLTF)
target_compile_options(tarmac_scene PRIVATE ${TARMAC_WARNINGS})

# The default airport is generated in the build from its description; the binary embeds
# the generated file, and a test checks it against assets/default_airport.gltf.
add_executable(tarmac_airport_gen app/airport_gen.cpp)
target_link_libraries(tarmac_airport_gen PRIVATE tarmac_scene)
set(AIRPORT_GLTF ${CMAKE_BINARY_DIR}/generated/default_airport.gltf)
set(AIRPORT_CPP ${CMAKE_BINARY_DIR}/generated/default_airport_gltf.cpp)
add_custom_command(
  OUTPUT ${AIRPORT_GLTF} ${AIRPORT_CPP}
  COMMAND tarmac_airport_gen ${AIRPORT_GLTF} ${AIRPORT_CPP}
  DEPENDS tarmac_airport_gen
  COMMENT "Generating the default airport")
add_custom_target(update-default-airport
  COMMAND ${CMAKE_COMMAND} -E copy ${AIRPORT_GLTF} ${CMAKE_SOURCE_DIR}/assets/default_airport.gltf
  DEPENDS ${AIRPORT_GLTF}
  COMMENT "Copying the generated default airport to assets/")

add_library(tarmac_core STATIC
  ${AIRPORT_CPP}
  app/barriers.cpp
  app/builtin_scene.cpp
  app/camera.cpp
  app/camera_path.cpp
  app/cli.cpp
  app/cmd_info.cpp
  app/cmd_render.cpp
  app/cmd_view.cpp
  app/command_common.cpp
  app/curve.cpp
  app/device.cpp
  app/frame.cpp
  app/gltf_loader.cpp
  app/gpu_scene.cpp
  app/grid.cpp
  app/ground.cpp
  app/headless.cpp
  app/image_io.cpp
  app/reference.cpp
  app/renderer.cpp
  app/overlay.cpp
  app/resources.cpp
  app/shaders.cpp
  app/swapchain.cpp
  app/viewer.cpp)
add_dependencies(tarmac_core tarmac_shaders)
target_include_directories(tarmac_core PUBLIC app shaders ${SHADER_OUT})
target_link_libraries(tarmac_core PUBLIC tarmac_scene Vulkan::Vulkan TinyGLTF::TinyGLTF PNG::PNG PkgConfig::STB glfw)
target_compile_options(tarmac_core PRIVATE ${TARMAC_WARNINGS})
target_compile_definitions(tarmac_scene PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY)

add_executable(tarmac app/main.cpp)
target_link_libraries(tarmac PRIVATE tarmac_core)
target_compile_options(tarmac PRIVATE ${TARMAC_WARNINGS})

if(TARMAC_SANITIZE)
  foreach(t tarmac_core tarmac)
    target_compile_options(${t} PUBLIC -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${t} PUBLIC -fsanitize=address,undefined)
  endforeach()
endif()

if(TARMAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
