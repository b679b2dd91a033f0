tarmac_layer(compare SOURCES image_compare.cpp LAYERS scene)
