tarmac_layer(window SOURCES overlay.cpp swapchain.cpp swapchain_presenter.cpp viewer.cpp LAYERS host LINK glfw PkgConfig::STB)
