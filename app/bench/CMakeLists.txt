tarmac_layer(bench SOURCES measure.cpp progress.cpp report.cpp run.cpp scaling.cpp views.cpp LAYERS host reference airport)
