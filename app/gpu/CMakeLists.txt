tarmac_layer(gpu
  SOURCES barriers.cpp device.cpp memory_pool.cpp pipelines.cpp render_pass.cpp resources.cpp session.cpp vk_check.cpp vk_dispatch.cpp
  LINK Vulkan::Vulkan tarmac_shader_interface tarmac_spirv_headers)
# Every Vulkan call of this layer and of everything that links it goes through the tables
# of gpu/vk_dispatch.h (the host's loader, or the linked one), not the loader's exports.
target_compile_definitions(tarmac_gpu PUBLIC VK_NO_PROTOTYPES)
target_compile_options(tarmac_gpu PUBLIC "SHELL:-include ${CMAKE_CURRENT_SOURCE_DIR}/vk_dispatch.h")
