find_package(GTest REQUIRED)
include(GoogleTest)

set(TEST_OUTPUT ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${TEST_OUTPUT})
set(TEST_DATA ${CMAKE_CURRENT_SOURCE_DIR}/data)

# Helpers for tests that run build/tarmac as a user would. Render tests pin lavapipe and
# the validation layer in runTarmac, so they hold however the test binary is started.
add_library(tarmac_test_support STATIC test_support.cpp scene_fixtures.cpp)
target_include_directories(tarmac_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tarmac_test_support PUBLIC tarmac_scene tarmac_compare GTest::gtest)
target_compile_definitions(tarmac_test_support PUBLIC
  TARMAC_EXE="$<TARGET_FILE:tarmac>"
  TARMAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  TARMAC_TEST_OUTPUT="${TEST_OUTPUT}")

# The accuracy harness of issue 8 (frames along the built-in paths, tarmac's coverage
# images, per-band figures and flicker) and a program that prints them.
add_library(tarmac_accuracy_lib STATIC accuracy/frames.cpp accuracy/render.cpp accuracy/metrics.cpp
  accuracy/reference_runs.cpp accuracy/layer_runs.cpp)
target_link_libraries(tarmac_accuracy_lib PUBLIC tarmac_reference tarmac_camera tarmac_test_support)
target_compile_options(tarmac_accuracy_lib PRIVATE ${TARMAC_WARNINGS})
add_executable(tarmac_accuracy accuracy/tarmac_accuracy.cpp)
target_link_libraries(tarmac_accuracy PRIVATE tarmac_accuracy_lib tarmac_airport)
target_compile_options(tarmac_accuracy PRIVATE ${TARMAC_WARNINGS})
add_dependencies(tarmac_accuracy tarmac)

# Unit tests link the layers below the GPU only: math, grid, loaders, paths, flight model,
# airport.
add_executable(tarmac_unit_tests test_curve.cpp test_overlap.cpp test_gpu_image_check.cpp test_grid.cpp test_loader.cpp test_hostile.cpp test_airport.cpp
  test_camera_path.cpp test_pyramid.cpp test_cell_split.cpp test_flight.cpp test_reference_convergence.cpp test_apt_dat.cpp
  test_apt_geometry.cpp test_apt_scene.cpp test_apt_real.cpp apt_test_support.cpp
  test_coverage_error.cpp test_seed_grid.cpp test_compare.cpp test_reference_layers.cpp)
target_compile_definitions(tarmac_unit_tests PRIVATE TARMAC_GENERATED_AIRPORT="${TARMAC_GENERATED_AIRPORT}")
target_link_libraries(tarmac_unit_tests PRIVATE tarmac_airport tarmac_accuracy_lib GTest::gtest_main)
add_dependencies(tarmac_unit_tests tarmac)
gtest_discover_tests(tarmac_unit_tests PROPERTIES LABELS unit)

# Issue 10's preprocessing timings: phases, peak memory and a hash of the output.
add_executable(tarmac_write_synthetic write_synthetic.cpp)
target_link_libraries(tarmac_write_synthetic PRIVATE tarmac_airport tarmac_scene)
target_compile_options(tarmac_write_synthetic PRIVATE ${TARMAC_WARNINGS})
add_executable(tarmac_prepare_timing prepare_timing.cpp)
target_link_libraries(tarmac_prepare_timing PRIVATE tarmac_airport tarmac_marking tarmac_bench tarmac_test_support)
target_compile_options(tarmac_prepare_timing PRIVATE ${TARMAC_WARNINGS})

# A Vulkan program with deliberate faults, which Validation.* runs to prove the layer
# settings the render tests use really report them.
add_executable(tarmac_vulkan_probe vulkan_probe.cpp)
target_link_libraries(tarmac_vulkan_probe PRIVATE tarmac_gpu)
target_compile_options(tarmac_vulkan_probe PRIVATE ${TARMAC_WARNINGS})

add_executable(tarmac_render_tests test_render_accuracy.cpp test_goldens.cpp test_cli.cpp test_ground.cpp test_view.cpp
  test_validation.cpp test_hard_cases.cpp test_hard_cameras.cpp test_hard_offsets.cpp hard_case_support.cpp
  test_apt_cli.cpp test_bench.cpp test_bitmap_render.cpp test_seed.cpp test_big_scene.cpp test_hosting.cpp
  test_screen_tiles.cpp)
target_link_libraries(tarmac_render_tests PRIVATE tarmac_airport tarmac_reference tarmac_test_support GTest::gtest_main)
target_compile_definitions(tarmac_render_tests PRIVATE TARMAC_VULKAN_PROBE="$<TARGET_FILE:tarmac_vulkan_probe>"
  TARMAC_MINIMAL_HOST="$<TARGET_FILE:tarmac_minimal_host>"
  TARMAC_THREE_CHANNEL_HOST="$<TARGET_FILE:tarmac_three_channel_host>")
add_dependencies(tarmac_render_tests tarmac tarmac_vulkan_probe tarmac_minimal_host tarmac_three_channel_host)
gtest_discover_tests(tarmac_render_tests PROPERTIES LABELS render)

# Issue 8's far-field targets at a CI size (160x90): band errors, ink and flicker against
# the reference along the approach and taxi paths. One test for the whole program: its
# seven tests share one measurement (~25 s).
# Bordered lines far away against the reference's union (issue 17).
add_executable(tarmac_bordered_far_tests test_bordered_far.cpp)
target_link_libraries(tarmac_bordered_far_tests PRIVATE tarmac_airport tarmac_accuracy_lib GTest::gtest_main)
target_compile_options(tarmac_bordered_far_tests PRIVATE ${TARMAC_WARNINGS})
add_dependencies(tarmac_bordered_far_tests tarmac)
gtest_discover_tests(tarmac_bordered_far_tests PROPERTIES LABELS render)

# Issue 19: filled regions against the reference's layers.
add_executable(tarmac_fill_tests test_fills.cpp)
target_link_libraries(tarmac_fill_tests PRIVATE tarmac_airport tarmac_accuracy_lib GTest::gtest_main)
target_compile_options(tarmac_fill_tests PRIVATE ${TARMAC_WARNINGS})
add_dependencies(tarmac_fill_tests tarmac)
gtest_discover_tests(tarmac_fill_tests PROPERTIES LABELS render)

add_executable(tarmac_terrain_tests test_terrain.cpp)
target_link_libraries(tarmac_terrain_tests PRIVATE tarmac_airport tarmac_accuracy_lib GTest::gtest_main)
target_compile_options(tarmac_terrain_tests PRIVATE ${TARMAC_WARNINGS})
add_dependencies(tarmac_terrain_tests tarmac)
gtest_discover_tests(tarmac_terrain_tests PROPERTIES LABELS render)

add_executable(tarmac_far_field_targets test_far_field_targets.cpp)
target_link_libraries(tarmac_far_field_targets PRIVATE tarmac_airport tarmac_accuracy_lib GTest::gtest_main)
add_dependencies(tarmac_far_field_targets tarmac)
add_test(NAME FarField.Targets COMMAND tarmac_far_field_targets)
set_tests_properties(FarField.Targets PROPERTIES LABELS render TIMEOUT 300)
add_custom_target(far-field-targets
  COMMAND $<TARGET_FILE:tarmac_far_field_targets>
  DEPENDS tarmac tarmac_far_field_targets
  COMMENT "Issue 8's far-field accuracy targets"
  VERBATIM)

# `cmake --build build --target update-goldens` rewrites tests/goldens/ from this machine.
add_custom_target(update-goldens
  COMMAND ${CMAKE_COMMAND} -E env TARMAC_UPDATE_GOLDENS=1 $<TARGET_FILE:tarmac_render_tests> --gtest_filter=Golden.*
  DEPENDS tarmac tarmac_render_tests
  COMMENT "Rewriting tests/goldens/ (review the images before committing them)"
  VERBATIM)

# The scene layer (the loaders) and the marking layer again under AddressSanitizer and
# UndefinedBehaviorSanitizer, from the layers' own source lists: hostile files must not
# read past a buffer or hit undefined behaviour.
get_property(scene_sources GLOBAL PROPERTY TARMAC_LAYER_scene_SOURCES)
get_property(marking_sources GLOBAL PROPERTY TARMAC_LAYER_marking_SOURCES)
get_property(compare_sources GLOBAL PROPERTY TARMAC_LAYER_compare_SOURCES)
set(SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
# The apt.dat reader and import (airport layer) join them; not the generated default airport.
set(apt_sanitized_sources)
foreach(f apt_dat apt_lines apt_scene bezier_fit local_frame runway_markings stroke_font)
  list(APPEND apt_sanitized_sources ${PROJECT_SOURCE_DIR}/app/airport/${f}.cpp)
endforeach()
add_library(tarmac_loader_sanitized STATIC ${scene_sources} ${marking_sources} ${compare_sources} ${apt_sanitized_sources})
target_include_directories(tarmac_loader_sanitized PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR}/app/include)
target_compile_definitions(tarmac_loader_sanitized PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY)
target_compile_options(tarmac_loader_sanitized PUBLIC ${SANITIZE_FLAGS})
target_link_options(tarmac_loader_sanitized PUBLIC ${SANITIZE_FLAGS})
target_link_libraries(tarmac_loader_sanitized PUBLIC TinyGLTF::TinyGLTF PNG::PNG PkgConfig::STB tarmac_shader_interface
  PkgConfig::GEOGRAPHICLIB)
add_executable(tarmac_loader_sanitized_tests test_loader.cpp test_hostile.cpp test_apt_dat.cpp test_apt_geometry.cpp
  test_apt_scene.cpp test_apt_real.cpp apt_test_support.cpp test_support.cpp)
target_include_directories(tarmac_loader_sanitized_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tarmac_loader_sanitized_tests PRIVATE tarmac_loader_sanitized GTest::gtest_main)
target_compile_definitions(tarmac_loader_sanitized_tests PRIVATE
  TARMAC_EXE="$<TARGET_FILE:tarmac>" TARMAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}" TARMAC_TEST_OUTPUT="${TEST_OUTPUT}/sanitized")
file(MAKE_DIRECTORY ${TEST_OUTPUT}/sanitized)
gtest_discover_tests(tarmac_loader_sanitized_tests TEST_PREFIX "Sanitized." PROPERTIES LABELS sanitized
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")

# A libFuzzer target for the loader, built with clang beside the main (gcc) build from the
# scene layer's source list, and run for a bounded time in the suite, seeded with the
# public test files.
option(TARMAC_FUZZ "Build and run the loader fuzz target (needs clang)" ON)
if(TARMAC_FUZZ)
  find_program(CLANGXX NAMES clang++ clang++-14 REQUIRED)
  set(FUZZ_EXE ${CMAKE_BINARY_DIR}/tests/fuzz_gltf_loader.bin)
  set(FUZZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gltf_loader.cpp ${scene_sources})
  # The same include directories and libraries the scene layer links, read from its targets.
  set(fuzz_flags)
  foreach(dep TinyGLTF::TinyGLTF PkgConfig::STB PNG::PNG)
    get_target_property(dirs ${dep} INTERFACE_INCLUDE_DIRECTORIES)
    if(dirs)
      list(TRANSFORM dirs PREPEND -I)
      list(APPEND fuzz_flags ${dirs})
    endif()
  endforeach()
  add_custom_command(
    OUTPUT ${FUZZ_EXE}
    COMMAND ${CLANGXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DGLM_FORCE_DEPTH_ZERO_TO_ONE -DGLM_FORCE_XYZW_ONLY -I${PROJECT_SOURCE_DIR}/app -I${PROJECT_SOURCE_DIR}/app/include
            ${fuzz_flags} ${FUZZ_SOURCES}
            "$<TARGET_LINKER_FILE:TinyGLTF::TinyGLTF>" "$<TARGET_PROPERTY:PkgConfig::STB,INTERFACE_LINK_LIBRARIES>"
            "$<TARGET_FILE:PNG::PNG>" "$<TARGET_FILE:ZLIB::ZLIB>" -o ${FUZZ_EXE}
    DEPENDS ${FUZZ_SOURCES}
    COMMAND_EXPAND_LISTS
    COMMENT "clang++ -fsanitize=fuzzer fuzz_gltf_loader")
  add_custom_target(tarmac_fuzz_target ALL DEPENDS ${FUZZ_EXE})
  set(FUZZ_CORPUS ${TEST_OUTPUT}/fuzz-corpus)
  file(MAKE_DIRECTORY ${FUZZ_CORPUS})
  add_test(NAME Fuzz.GltfLoader
    COMMAND ${FUZZ_EXE} -seed=1 -max_total_time=30 -rss_limit_mb=2048 -timeout=10 -max_len=131072
            -artifact_prefix=${TEST_OUTPUT}/fuzz- ${FUZZ_CORPUS}
            ${TEST_DATA}/gltf/glTF-Validator_buffer ${TEST_DATA}/gltf/glTF-Validator_mesh
            ${TEST_DATA}/gltf/tinygltf/BoundsChecking ${PROJECT_SOURCE_DIR}/assets)
  set_tests_properties(Fuzz.GltfLoader PROPERTIES LABELS fuzz TIMEOUT 120)

  # The apt.dat reader and import the same way, seeded with a small airport of every row
  # kind and (cut to -max_len) the shared test file.
  set(FUZZ_APT_EXE ${CMAKE_BINARY_DIR}/tests/fuzz_apt_dat.bin)
  set(FUZZ_APT_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_apt_dat.cpp ${PROJECT_SOURCE_DIR}/app/scene/scene.cpp
      ${apt_sanitized_sources})
  add_custom_command(
    OUTPUT ${FUZZ_APT_EXE}
    COMMAND ${CLANGXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DGLM_FORCE_DEPTH_ZERO_TO_ONE -DGLM_FORCE_XYZW_ONLY -I${PROJECT_SOURCE_DIR}/app -I${PROJECT_SOURCE_DIR}/app/include
            ${FUZZ_APT_SOURCES} -lGeographicLib -o ${FUZZ_APT_EXE}
    DEPENDS ${FUZZ_APT_SOURCES}
    COMMAND_EXPAND_LISTS
    COMMENT "clang++ -fsanitize=fuzzer fuzz_apt_dat")
  add_custom_target(tarmac_fuzz_apt_target ALL DEPENDS ${FUZZ_APT_EXE})
  set(FUZZ_APT_CORPUS ${TEST_OUTPUT}/fuzz-apt-corpus)
  file(MAKE_DIRECTORY ${FUZZ_APT_CORPUS})
  add_test(NAME Fuzz.AptDat
    COMMAND ${FUZZ_APT_EXE} -seed=1 -max_total_time=20 -rss_limit_mb=2048 -timeout=10 -max_len=65536
            -artifact_prefix=${TEST_OUTPUT}/fuzz-apt- ${FUZZ_APT_CORPUS} ${TEST_DATA}/apt-seeds ${TEST_DATA}/apt)
  set_tests_properties(Fuzz.AptDat PROPERTIES LABELS fuzz TIMEOUT 120)
endif()

# The window driven by keystrokes (xdotool) under Xvfb.
add_test(NAME View.Interactive
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/with_xvfb.sh ${CMAKE_CURRENT_SOURCE_DIR}/interactive_view.sh
          $<TARGET_FILE:tarmac> ${TEST_OUTPUT}/view-interactive)
set_tests_properties(View.Interactive PROPERTIES LABELS render TIMEOUT 120)

# The layering is enforced at configure time: a copy of the tree whose marking layer
# includes a window header must fail to configure, naming the file.
add_test(NAME Layers.UpwardIncludeIsRefused
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${TEST_OUTPUT}/layers
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_check.cmake)
set_tests_properties(Layers.UpwardIncludeIsRefused PROPERTIES LABELS unit TIMEOUT 120)

# The repository stands alone, as a user clones it: no file names the shared folder beside
# the checkout, and the data-reading tests pass with that folder hidden (no second build).
add_test(NAME Standalone.NothingReadsTheSharedFolder
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/standalone_check.sh ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
set_tests_properties(Standalone.NothingReadsTheSharedFolder PROPERTIES LABELS standalone TIMEOUT 900 RUN_SERIAL TRUE)

# The bitmap method's bake, in process on lavapipe (texel alignment of the GPU bake).
add_executable(tarmac_bitmap_tests test_bitmap_bake.cpp)
target_link_libraries(tarmac_bitmap_tests PRIVATE tarmac_render GTest::gtest_main)
target_compile_options(tarmac_bitmap_tests PRIVATE ${TARMAC_WARNINGS})
gtest_discover_tests(tarmac_bitmap_tests PROPERTIES LABELS render)

# The library's API in process, on lavapipe under validation: refusals (a device without a
# needed feature, unsupported targets, bad views and polylines), scenes swapped while
# frames are in flight, preparation off the frame, a context destroyed with frames in
# flight, and the host's own polylines. It links the shared library, as a host does.
add_executable(tarmac_api_tests test_api.cpp)
target_link_libraries(tarmac_api_tests PRIVATE tarmac_example_device GTest::gtest_main)
target_compile_definitions(tarmac_api_tests PRIVATE
  TARMAC_TEST_APT_DAT="${PROJECT_SOURCE_DIR}/tests/data/apt/xplane_airports_test_apt.dat")
target_compile_options(tarmac_api_tests PRIVATE ${TARMAC_WARNINGS})
gtest_discover_tests(tarmac_api_tests PROPERTIES LABELS render)

# The installed package, consumed by a project outside the build tree (the example
# hosts, built on their own with find_package), renders a frame under validation.
add_test(NAME Embedding.InstalledPackageBuildsAndRenders
  COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${TEST_OUTPUT}/embedding
          -DGENERATOR=${CMAKE_GENERATOR} -P ${CMAKE_CURRENT_SOURCE_DIR}/embedding_check.cmake)
set_tests_properties(Embedding.InstalledPackageBuildsAndRenders PROPERTIES LABELS render TIMEOUT 300)
add_test(NAME Readme.EmbeddingCodeIsTheMinimalHost
  COMMAND ${CMAKE_COMMAND} -DSOURCE=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_check.cmake)
set_tests_properties(Readme.EmbeddingCodeIsTheMinimalHost PROPERTIES LABELS unit)

# The device memory pool: its bookkeeping alone, then on the device under validation.
add_executable(tarmac_memory_pool_tests test_memory_pool.cpp test_memory_pool_device.cpp)
target_link_libraries(tarmac_memory_pool_tests PRIVATE tarmac_gpu GTest::gtest_main)
target_compile_options(tarmac_memory_pool_tests PRIVATE ${TARMAC_WARNINGS})
gtest_discover_tests(tarmac_memory_pool_tests PROPERTIES LABELS render)

# The marking pass on corrupted buffers, in process (the CLI's own host, a prepared scene
# changed after the CPU's check).
add_executable(tarmac_gpu_hostile_tests test_gpu_hostile.cpp)
target_link_libraries(tarmac_gpu_hostile_tests PRIVATE tarmac_host tarmac_airport GTest::gtest_main)
target_compile_options(tarmac_gpu_hostile_tests PRIVATE ${TARMAC_WARNINGS})
gtest_discover_tests(tarmac_gpu_hostile_tests PROPERTIES LABELS render)
