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

add_executable(tarmac_unit_tests test_curve.cpp test_grid.cpp test_loader.cpp test_airport.cpp)
target_compile_definitions(tarmac_unit_tests PRIVATE TARMAC_GENERATED_AIRPORT="${CMAKE_BINARY_DIR}/generated/default_airport.gltf")
target_link_libraries(tarmac_unit_tests PRIVATE tarmac_test_support GTest::gtest_main)
gtest_discover_tests(tarmac_unit_tests PROPERTIES LABELS unit)

add_executable(tarmac_render_tests test_render_accuracy.cpp test_goldens.cpp test_cli.cpp test_ground.cpp test_scenes.cpp)
target_link_libraries(tarmac_render_tests PRIVATE tarmac_test_support GTest::gtest_main)
add_dependencies(tarmac_render_tests tarmac)
gtest_discover_tests(tarmac_render_tests PROPERTIES LABELS render)

# `cmake --build build --target update-goldens` rewrites tests/goldens/ from this machine.
add_custom_target(update-goldens
  COMMAND ${CMAKE_COMMAND} -E env TARMAC_UPDATE_GOLDENS=1 $<TARGET_FILE:tarmac_render_tests> --gtest_filter=Golden.*
  DEPENDS tarmac tarmac_render_tests
  COMMENT "Rewriting tests/goldens/ (review the images before committing them)"
  VERBATIM)
