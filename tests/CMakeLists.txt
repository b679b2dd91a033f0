find_package(GTest REQUIRED)
include(GoogleTest)

set(TEST_OUTPUT ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${TEST_OUTPUT})

# Render tests pin lavapipe and the validation layer in test_support.cpp's runTarmac,
# so they hold however the test binary is started.

add_library(tarmac_test_support STATIC test_support.cpp)
target_link_libraries(tarmac_test_support PUBLIC tarmac_core GTest::gtest)
target_compile_definitions(tarmac_test_support PUBLIC
  TARMAC_EXE="$<TARGET_FILE:tarmac>"
  TARMAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TARMAC_TEST_OUTPUT="${TEST_OUTPUT}")

add_executable(tarmac_unit_tests test_curve.cpp test_grid.cpp test_loader.cpp test_hostile.cpp test_airport.cpp test_camera_path.cpp)
target_compile_definitions(tarmac_unit_tests PRIVATE TARMAC_GENERATED_AIRPORT="${CMAKE_BINARY_DIR}/generated/default_airport.gltf")
target_link_libraries(tarmac_unit_tests PRIVATE tarmac_test_support GTest::gtest_main)
gtest_discover_tests(tarmac_unit_tests PROPERTIES LABELS unit)

add_executable(tarmac_render_tests test_render_accuracy.cpp test_goldens.cpp test_cli.cpp test_ground.cpp test_view.cpp test_scenes.cpp)
target_link_libraries(tarmac_render_tests PRIVATE tarmac_test_support GTest::gtest_main)
add_dependencies(tarmac_render_tests tarmac)
gtest_discover_tests(tarmac_render_tests PROPERTIES LABELS render)

# `cmake --build build --target update-goldens` rewrites tests/goldens/ from this machine.
add_custom_target(update-goldens
  COMMAND ${CMAKE_COMMAND} -E env TARMAC_UPDATE_GOLDENS=1 $<TARGET_FILE:tarmac_render_tests> --gtest_filter=Golden.*
  DEPENDS tarmac tarmac_render_tests
  COMMENT "Rewriting tests/goldens/ (review the images before committing them)"
  VERBATIM)

# The loader and its tests again under AddressSanitizer and UndefinedBehaviorSanitizer:
# hostile files must not read past a buffer or hit undefined behaviour.
set(SANITIZE_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_library(tarmac_loader_sanitized STATIC
  ../app/gltf_loader.cpp ../app/gltf_writer.cpp ../app/scene.cpp ../app/atomic_file.cpp ../app/curve.cpp)
target_link_libraries(tarmac_loader_sanitized PUBLIC PNG::PNG)
target_include_directories(tarmac_loader_sanitized PUBLIC ../app ../shaders)
target_compile_definitions(tarmac_loader_sanitized PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_XYZW_ONLY)
target_compile_options(tarmac_loader_sanitized PUBLIC ${SANITIZE_FLAGS})
target_link_options(tarmac_loader_sanitized PUBLIC ${SANITIZE_FLAGS})
target_link_libraries(tarmac_loader_sanitized PUBLIC TinyGLTF::TinyGLTF PkgConfig::STB)
add_executable(tarmac_loader_sanitized_tests test_loader.cpp test_hostile.cpp test_support.cpp ../app/image_io.cpp)
target_link_libraries(tarmac_loader_sanitized_tests PRIVATE tarmac_loader_sanitized GTest::gtest_main)
target_compile_definitions(tarmac_loader_sanitized_tests PRIVATE
  TARMAC_EXE="$<TARGET_FILE:tarmac>" TARMAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}" TARMAC_TEST_OUTPUT="${TEST_OUTPUT}/sanitized")
file(MAKE_DIRECTORY ${TEST_OUTPUT}/sanitized)
gtest_discover_tests(tarmac_loader_sanitized_tests TEST_PREFIX "Sanitized." PROPERTIES LABELS sanitized
  ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=0")

# A libFuzzer target for the loader, built with clang beside the main (gcc) build and run
# for a bounded time in the suite, seeded with the public test files.
option(TARMAC_FUZZ "Build and run the loader fuzz target (needs clang)" ON)
if(TARMAC_FUZZ)
  find_program(CLANGXX NAMES clang++ clang++-14 REQUIRED)
  set(FUZZ_EXE ${CMAKE_BINARY_DIR}/tests/fuzz_gltf_loader.bin)
  set(FUZZ_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_gltf_loader.cpp ${CMAKE_SOURCE_DIR}/app/gltf_loader.cpp
    ${CMAKE_SOURCE_DIR}/app/scene.cpp)
  add_custom_command(
    OUTPUT ${FUZZ_EXE}
    COMMAND ${CLANGXX} -std=c++20 -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DGLM_FORCE_DEPTH_ZERO_TO_ONE -DGLM_FORCE_XYZW_ONLY -I${CMAKE_SOURCE_DIR}/app -I${CMAKE_SOURCE_DIR}/shaders
            -I/usr/include/stb ${FUZZ_SOURCES} -ltinygltf -lstb -o ${FUZZ_EXE}
    DEPENDS ${FUZZ_SOURCES}
    COMMENT "clang++ -fsanitize=fuzzer fuzz_gltf_loader")
  add_custom_target(tarmac_fuzz_target ALL DEPENDS ${FUZZ_EXE})
  set(FUZZ_CORPUS ${TEST_OUTPUT}/fuzz-corpus)
  file(MAKE_DIRECTORY ${FUZZ_CORPUS})
  add_test(NAME Fuzz.GltfLoader
    COMMAND ${FUZZ_EXE} -seed=1 -max_total_time=30 -rss_limit_mb=2048 -timeout=10 -max_len=131072
            -artifact_prefix=${TEST_OUTPUT}/fuzz- ${FUZZ_CORPUS}
            ${CMAKE_SOURCE_DIR}/../shared/data/gltf/glTF-Validator_buffer
            ${CMAKE_SOURCE_DIR}/../shared/data/gltf/glTF-Validator_mesh
            ${CMAKE_SOURCE_DIR}/../shared/data/gltf/tinygltf/BoundsChecking
            ${CMAKE_SOURCE_DIR}/assets)
  set_tests_properties(Fuzz.GltfLoader PROPERTIES LABELS fuzz TIMEOUT 120)
endif()

# The window driven by keystrokes (xdotool) under Xvfb.
add_test(NAME View.Interactive
  COMMAND xvfb-run -a -s "-screen 0 1600x1200x24" ${CMAKE_CURRENT_SOURCE_DIR}/interactive_view.sh
          $<TARGET_FILE:tarmac> ${TEST_OUTPUT}/view-interactive)
set_tests_properties(View.Interactive PROPERTIES LABELS render TIMEOUT 120)
