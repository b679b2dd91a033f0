find_package(GTest REQUIRED)
include(GoogleTest)

set(TEST_OUTPUT ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${TEST_OUTPUT})

# Render tests pin lavapipe and run under the validation layer (DEVELOPERS.md).
set(TARMAC_TEST_ENV
  VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
  VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation
  NODEVICE_SELECT=1
  LVP_POISON_MEMORY=true)

add_library(tarmac_test_support STATIC test_support.cpp)
target_link_libraries(tarmac_test_support PUBLIC tarmac_core GTest::gtest)
target_compile_definitions(tarmac_test_support PUBLIC
  TARMAC_EXE="$<TARGET_FILE:tarmac>"
  TARMAC_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  TARMAC_TEST_OUTPUT="${TEST_OUTPUT}")

add_executable(tarmac_unit_tests test_curve.cpp test_grid.cpp test_loader.cpp)
target_link_libraries(tarmac_unit_tests PRIVATE tarmac_test_support GTest::gtest_main)
gtest_discover_tests(tarmac_unit_tests PROPERTIES LABELS unit)
