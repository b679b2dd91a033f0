tarmac_layer(api SOURCES context.cpp scene_data.cpp version.cpp LAYERS render airport)
