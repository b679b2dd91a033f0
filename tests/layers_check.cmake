# Configures a copy of the tree twice: as it is (must succeed) and with one upward include
# added to the marking layer (must fail, naming the file and the layer).
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
file(COPY ${SOURCE}/app ${SOURCE}/shaders ${SOURCE}/CMakeLists.txt DESTINATION ${WORK}/src)

execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/ok -G ${GENERATOR} -DTARMAC_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the unchanged tree failed to configure:\n${err}")
endif()

file(READ ${WORK}/src/app/marking/grid.cpp grid)
file(WRITE ${WORK}/src/app/marking/grid.cpp "#include \"window/viewer.h\"\n${grid}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/bad -G ${GENERATOR} -DTARMAC_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "an include of window/ from marking/ configured without complaint")
endif()
string(REGEX REPLACE "[ \n]+" " " flat "${err}")
string(FIND "${flat}" "grid.cpp: includes window/, which layer marking does not depend on" at)
if(at EQUAL -1)
  message(FATAL_ERROR "configure failed, but not with the layering message:\n${err}")
endif()
message(STATUS "upward include refused as expected")

# The command line is a host of the library: a CLI file that includes the renderer's own
# header (a private path around the public API) must fail to configure too.
file(WRITE ${WORK}/src/app/marking/grid.cpp "${grid}")
file(READ ${WORK}/src/app/cli/cmd_render.cpp render)
file(WRITE ${WORK}/src/app/cli/cmd_render.cpp "#include \"render/renderer.h\"\n${render}")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/private -G ${GENERATOR} -DTARMAC_BUILD_TESTS=OFF
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "the CLI including render/renderer.h configured without complaint")
endif()
string(REGEX REPLACE "[ \n]+" " " flat "${err}")
string(FIND "${flat}" "cmd_render.cpp: includes render/renderer.h, the renderer's inside" at)
if(at EQUAL -1)
  message(FATAL_ERROR "configure failed, but not with the host message:\n${err}")
endif()
message(STATUS "a private path from the CLI into the renderer refused as expected")
