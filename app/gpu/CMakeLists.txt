tarmac_layer(gpu
  SOURCES barriers.cpp device.cpp pipelines.cpp render_pass.cpp resources.cpp session.cpp vk_check.cpp
  LINK Vulkan::Vulkan tarmac_shader_interface tarmac_spirv_headers)
