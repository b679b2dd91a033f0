tarmac_layer(api SOURCES context.cpp scene_data.cpp LAYERS render airport)
