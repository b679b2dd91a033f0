tarmac_layer(window SOURCES overlay.cpp swapchain.cpp viewer.cpp LAYERS render LINK glfw PkgConfig::STB)
