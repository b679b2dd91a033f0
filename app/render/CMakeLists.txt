tarmac_layer(render SOURCES bitmap.cpp bitmap_bake.cpp bitmap_mips.cpp bitmap_plan.cpp frame.cpp frame_loop.cpp ground.cpp method.cpp readback.cpp renderer.cpp LAYERS gpu marking camera)
