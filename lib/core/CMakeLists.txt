plb_layer(core
  SOURCES errors.cpp random.cpp json_util.cpp image_io.cpp safe_file.cpp budget.cpp parallel.cpp memory.cpp names.cpp disk_cache.cpp
  LIBS OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json Threads::Threads)
# core/vector_clones.h: no fused multiply-adds where a loop is compiled for several instruction sets
set_source_files_properties(random.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
