plb_layer(image
  SOURCES image_pipeline.cpp metrics.cpp
  DEPS core model device strokes)
