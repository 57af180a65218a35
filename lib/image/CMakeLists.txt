plb_layer(image
  SOURCES image_pipeline.cpp metrics.cpp api_ops.cpp
  DEPS core model device strokes)
