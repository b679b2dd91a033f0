# The installed package, as a host project uses it: `cmake --install` the build into a
# prefix, configure the example hosts' sources as a project of their own outside the
# build tree (find_package(tarmac CONFIG REQUIRED), target_link_libraries(... tarmac::tarmac)),
# build them and render one frame under the validation layer.
# cmake -DBUILD=... -DSOURCE=... -DWORK=... -DGENERATOR=... -P embedding_check.cmake
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${ARGN}\n${out}\n${err}")
  endif()
  set(last_err "${err}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
foreach(f include/tarmac/tarmac.h include/tarmac/version.h lib/libtarmac.so lib/cmake/tarmac/tarmacConfig.cmake
        lib/cmake/tarmac/tarmacConfigVersion.cmake)
  if(NOT EXISTS ${WORK}/prefix/${f})
    message(FATAL_ERROR "the install lacks ${f}")
  endif()
endforeach()
file(COPY ${SOURCE}/app/examples/ DESTINATION ${WORK}/host)
run(${CMAKE_COMMAND} -S ${WORK}/host -B ${WORK}/host/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DCMAKE_PREFIX_PATH=${WORK}/prefix)
run(${CMAKE_COMMAND} --build ${WORK}/host/build)
run(${CMAKE_COMMAND} -E env VK_DRIVER_FILES=/usr/share/vulkan/icd.d/lvp_icd.x86_64.json
    VK_INSTANCE_LAYERS=VK_LAYER_KHRONOS_validation NODEVICE_SELECT=1 LVP_POISON_MEMORY=true
    ${WORK}/host/build/tarmac_minimal_host ${WORK}/frame.png)
message(STATUS "${last_err}")
if(NOT last_err MATCHES "validation layer: active" OR NOT last_err MATCHES "validation errors: 0")
  message(FATAL_ERROR "the frame was not rendered cleanly under validation:\n${last_err}")
endif()
if(NOT EXISTS ${WORK}/frame.png)
  message(FATAL_ERROR "no frame written")
endif()
# The library linked is the installed one, not the build tree's.
file(GET_RUNTIME_DEPENDENCIES EXECUTABLES ${WORK}/host/build/tarmac_minimal_host RESOLVED_DEPENDENCIES_VAR deps
     DIRECTORIES ${WORK}/prefix/lib)
list(FILTER deps INCLUDE REGEX "libtarmac")
if(NOT deps MATCHES "${WORK}/prefix/lib")
  message(FATAL_ERROR "the host did not link the installed libtarmac: ${deps}")
endif()
message(STATUS "installed package: built and rendered ${WORK}/frame.png with ${deps}")
