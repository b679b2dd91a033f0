# Example hosts of tarmac. Built in the tree (tarmac::tarmac is the library target), or
# on their own against the installed package:
#   cmake -S app/examples -B build-examples -DCMAKE_PREFIX_PATH=/usr/local
cmake_minimum_required(VERSION 3.25)
if(NOT TARGET tarmac::tarmac)
  project(tarmac_examples LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  find_package(tarmac 0.3 CONFIG REQUIRED)
endif()
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# The minimal host's own shaders, compiled into a header of SPIR-V words.
set(box_header ${CMAKE_CURRENT_BINARY_DIR}/box_shaders.h)
add_custom_command(OUTPUT ${box_header}
  COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 --quiet --vn box_vert -o box_vert.h ${CMAKE_CURRENT_SOURCE_DIR}/box.vert
  COMMAND ${GLSLANG_VALIDATOR} --target-env vulkan1.3 --quiet --vn box_frag -o box_frag.h ${CMAKE_CURRENT_SOURCE_DIR}/box.frag
  COMMAND ${CMAKE_COMMAND} -E echo "#pragma once" > box_shaders.h
  COMMAND ${CMAKE_COMMAND} -E echo "#include \"box_vert.h\"" >> box_shaders.h
  COMMAND ${CMAKE_COMMAND} -E echo "#include \"box_frag.h\"" >> box_shaders.h
  DEPENDS box.vert box.frag
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  COMMENT "glslangValidator: the minimal host's shaders"
  VERBATIM)

add_library(tarmac_example_device STATIC example_device.cpp)
target_link_libraries(tarmac_example_device PUBLIC tarmac::tarmac)
target_include_directories(tarmac_example_device PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(tarmac_minimal_host minimal_host.cpp ${box_header})
target_include_directories(tarmac_minimal_host PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_link_libraries(tarmac_minimal_host PRIVATE tarmac_example_device)

add_executable(tarmac_three_channel_host three_channel_host.cpp)
target_link_libraries(tarmac_three_channel_host PRIVATE tarmac_example_device)

if(TARGET tarmac)
  set_target_properties(tarmac_minimal_host tarmac_three_channel_host PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                        ${CMAKE_BINARY_DIR})
endif()
