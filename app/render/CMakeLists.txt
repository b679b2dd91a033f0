tarmac_layer(render SOURCES frame.cpp frame_loop.cpp ground.cpp method.cpp readback.cpp renderer.cpp LAYERS gpu marking camera)
