plb_layer(image
  SOURCES image_pipeline.cpp
  DEPS core model device strokes)
