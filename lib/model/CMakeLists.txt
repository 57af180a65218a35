plb_layer(model
  SOURCES params.cpp params_json.cpp grades.cpp tip.cpp paper_texture.cpp dab.cpp reference.cpp scheduler.cpp
  DEPS core)
