# Each folder under app/ is one layer and one static library, tarmac_<folder>. A layer
# names the layers it uses, which must already exist (so the order below is the
# architecture, bottom up), and configuring fails when a file includes a header of a layer
# it does not depend on: dependencies only point down.
#
#   cli       argument parsing, the subcommands
#   bench     tarmac bench: every method on the same frames, error, plots -> host reference airport
#   window    the GLFW viewer: swapchain and its presenter, overlay  -> host
#   host      the CLI as a host of the library: its device, cameras, frames -> api
#   api       the library's public API (include/tarmac/tarmac.h)    -> render airport
#   render    renderer, passes, views, frame loop, readback          -> gpu marking camera
#   gpu       device, resources, barriers, pipelines, owners         -> (shaders only)
#   reference the CPU coverage reference (double, supersampled) and error -> marking camera
#   camera    camera, camera paths, the viewer's flight model        -> scene
#   marking   curves, the grid, GPU-ready scene data (no Vulkan)      -> scene
#   airport   default airport, runway markings, apt.dat import          -> scene
#   compare   the screenshot gate: image comparison, diff images, renderer stamps -> scene
#   scene     scene model, glTF loader and writer, image and file I/O
set(TARMAC_LAYERS scene compare airport marking camera reference gpu render api host window bench cli)
# The command line's layers are a host of the library: they may use its frame loop and
# readback (render/frame_loop.h, render/readback.h), never these.
set(TARMAC_HOST_LAYERS host window bench cli)
set(TARMAC_RENDERER_HEADERS "render/renderer.h|render/method.h|render/view.h|render/ground.h|render/bitmap[a-z_]*.h|api/context.h")

function(tarmac_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;LAYERS;LINK" ${ARGN})
  add_library(tarmac_${name} STATIC ${L_SOURCES})
  target_include_directories(tarmac_${name} PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/app/include)
  target_compile_options(tarmac_${name} PRIVATE ${TARMAC_WARNINGS})
  # Position-independent and hidden: the layers below the API also make libtarmac.so,
  # which exports the public API alone (include/tarmac/export.h).
  set_target_properties(tarmac_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON CXX_VISIBILITY_PRESET hidden
                                                  VISIBILITY_INLINES_HIDDEN ON)
  target_compile_definitions(tarmac_${name} PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY)
  set(allowed ${name})
  foreach(dep ${L_LAYERS})
    if(NOT TARGET tarmac_${dep})
      message(FATAL_ERROR "layer ${name} uses ${dep}, which is not below it")
    endif()
    target_link_libraries(tarmac_${name} PUBLIC tarmac_${dep})
    get_property(below GLOBAL PROPERTY TARMAC_LAYER_${dep}_REACHES)
    list(APPEND allowed ${dep} ${below})
  endforeach()
  list(REMOVE_DUPLICATES allowed)
  set_property(GLOBAL PROPERTY TARMAC_LAYER_${name}_REACHES ${allowed})
  target_link_libraries(tarmac_${name} PUBLIC ${L_LINK})
  list(TRANSFORM L_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/ REGEX "^[^/]")
  set_property(GLOBAL PROPERTY TARMAC_LAYER_${name}_SOURCES ${L_SOURCES})
  file(GLOB files ${CMAKE_CURRENT_SOURCE_DIR}/*.h ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  foreach(f ${files})
    file(STRINGS ${f} lines REGEX "^#include \"[a-z_]+/")
    foreach(line ${lines})
      string(REGEX REPLACE "^#include \"([a-z_]+)/.*" "\\1" layer "${line}")
      if(layer IN_LIST TARMAC_LAYERS AND NOT layer IN_LIST allowed)
        message(FATAL_ERROR "${f}: includes ${layer}/, which layer ${name} does not depend on (it may use: ${allowed})")
      endif()
      # The library's hosts reach the renderer through its public API alone.
      if(name IN_LIST TARMAC_HOST_LAYERS AND line MATCHES "^#include \"(${TARMAC_RENDERER_HEADERS})\"")
        message(FATAL_ERROR "${f}: includes ${CMAKE_MATCH_1}, the renderer's inside: a host draws through tarmac/tarmac.h")
      endif()
    endforeach()
  endforeach()
endfunction()

include(GNUInstallDirs)
foreach(layer ${TARMAC_LAYERS})
  add_subdirectory(${layer})
endforeach()

# The library a host links, tarmac::tarmac: the layers up to the API in one shared
# library (the SPIR-V inside it), public headers in app/include/tarmac.
add_library(tarmac_library SHARED library.cpp)
set_target_properties(tarmac_library PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(tarmac_library PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,tarmac_api>")
target_link_libraries(tarmac_library PUBLIC Vulkan::Vulkan)
target_include_directories(tarmac_library PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/app/include>
                                                 $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(tarmac_library PROPERTIES OUTPUT_NAME tarmac EXPORT_NAME tarmac VERSION ${PROJECT_VERSION}
                                                SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR}
                                                LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
add_library(tarmac::tarmac ALIAS tarmac_library)

add_executable(tarmac main.cpp)
# build/tarmac, where the README and users look for it.
set_target_properties(tarmac PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
target_link_libraries(tarmac PRIVATE tarmac_cli)
target_compile_options(tarmac PRIVATE ${TARMAC_WARNINGS})

if(TARMAC_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

# cmake --install: headers, library and a package config, so a host writes
# find_package(tarmac CONFIG REQUIRED) and target_link_libraries(host tarmac::tarmac).
include(CMakePackageConfigHelpers)
install(TARGETS tarmac_library EXPORT tarmacTargets LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/app/include/tarmac DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS tarmac RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT tarmacTargets NAMESPACE tarmac:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tarmac)
configure_package_config_file(${CMAKE_CURRENT_SOURCE_DIR}/tarmacConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/tarmacConfig.cmake INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tarmac)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/tarmacConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/tarmacConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/tarmacConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/tarmac)
