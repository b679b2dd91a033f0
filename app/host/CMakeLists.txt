tarmac_layer(host SOURCES hosting.cpp LAYERS api)
