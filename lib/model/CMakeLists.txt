plb_layer(model
  SOURCES params.cpp params_json.cpp grades.cpp tip.cpp paper_texture.cpp paper_relief.cpp dab.cpp scheduler.cpp
  DEPS core)
# The texture is the same bits on every machine (core/vector_clones.h): no fused multiply-adds.
# No trapping math: the selects and clamps of its loops may run in vector registers (FP exceptions
# are never read; the values do not change).
set_source_files_properties(paper_texture.cpp paper_relief.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off;-fno-trapping-math")
