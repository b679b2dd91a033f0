# The truth for coverage, independent of the shader: the tests measure against it, and
# `tarmac bench` reports every method's error against it.
tarmac_layer(reference SOURCES coverage_error.cpp fill.cpp footprint.cpp reference.cpp stroke.cpp surface.cpp LAYERS marking camera)
