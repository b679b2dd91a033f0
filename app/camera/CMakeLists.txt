tarmac_layer(camera SOURCES camera.cpp camera_path.cpp flight.cpp LAYERS scene)
