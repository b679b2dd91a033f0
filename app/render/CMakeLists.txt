tarmac_layer(render SOURCES bitmap.cpp bitmap_bake.cpp bitmap_mips.cpp bitmap_plan.cpp frame_loop.cpp view.cpp ground.cpp method.cpp readback.cpp renderer.cpp LAYERS gpu marking camera)
