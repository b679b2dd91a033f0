tarmac_layer(marking SOURCES curve.cpp grid.cpp prepared_scene.cpp LAYERS scene LINK tarmac_shader_interface)
