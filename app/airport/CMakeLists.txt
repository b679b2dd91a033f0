# The default airport is generated in the build from its description; the library embeds
# the generated file, and a test checks it against assets/default_airport.gltf.
set(generator_sources default_airport.cpp runway_markings.cpp stroke_font.cpp)
add_executable(tarmac_airport_gen airport_gen.cpp ${generator_sources})
target_link_libraries(tarmac_airport_gen PRIVATE tarmac_scene)
target_compile_options(tarmac_airport_gen PRIVATE ${TARMAC_WARNINGS})

set(AIRPORT_GLTF ${CMAKE_BINARY_DIR}/generated/default_airport.gltf)
set(AIRPORT_CPP ${CMAKE_BINARY_DIR}/generated/default_airport_gltf.cpp)
set(TARMAC_GENERATED_AIRPORT ${AIRPORT_GLTF} CACHE INTERNAL "the generated default airport, for its drift test")
add_custom_command(
  OUTPUT ${AIRPORT_GLTF} ${AIRPORT_CPP}
  COMMAND tarmac_airport_gen ${AIRPORT_GLTF} ${AIRPORT_CPP}
  DEPENDS tarmac_airport_gen
  COMMENT "Generating the default airport")
add_custom_target(update-default-airport
  COMMAND ${CMAKE_COMMAND} -E copy ${AIRPORT_GLTF} ${PROJECT_SOURCE_DIR}/assets/default_airport.gltf
  DEPENDS ${AIRPORT_GLTF}
  COMMENT "Copying the generated default airport to assets/")

# apt.dat import; the local frame is GeographicLib's tangent plane (libgeographiclib-dev).
set(apt_sources apt_dat.cpp apt_lines.cpp apt_scene.cpp bezier_fit.cpp local_frame.cpp)
tarmac_layer(airport SOURCES ${generator_sources} ${apt_sources} builtin_scene.cpp synthetic_scene.cpp terrain.cpp ${AIRPORT_CPP} LAYERS scene
  LINK PkgConfig::GEOGRAPHICLIB)
