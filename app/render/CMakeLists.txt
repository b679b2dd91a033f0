tarmac_layer(render SOURCES frame.cpp ground.cpp headless.cpp renderer.cpp LAYERS gpu marking camera)
