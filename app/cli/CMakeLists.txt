tarmac_layer(cli
  SOURCES args.cpp cmd_bench.cpp cmd_compare.cpp cmd_convert.cpp cmd_info.cpp cmd_render.cpp cmd_view.cpp command_setup.cpp video.cpp
  LAYERS window bench host airport compare)
