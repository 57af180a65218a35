plb_layer(core
  SOURCES errors.cpp random.cpp json_util.cpp image_io.cpp text_file.cpp
  LIBS OpenImageIO::OpenImageIO nlohmann_json::nlohmann_json Threads::Threads)
