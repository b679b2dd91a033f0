tarmac_layer(scene
  SOURCES atomic_file.cpp gltf_accessors.cpp gltf_extras.cpp gltf_loader.cpp gltf_model.cpp gltf_nodes.cpp gltf_writer.cpp
          image_io.cpp scene.cpp texture_fit.cpp triangle_grid.cpp values.cpp
  LINK TinyGLTF::TinyGLTF PNG::PNG PkgConfig::STB)
