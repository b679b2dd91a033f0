tarmac_layer(marking SOURCES cell_split.cpp curve.cpp grid.cpp grid_pyramid.cpp hulls.cpp overfull_cells.cpp prepared_scene.cpp seed_grid.cpp stand_ins.cpp LAYERS scene LINK tarmac_shader_interface)
