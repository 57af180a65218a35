plb_layer(image
  SOURCES image_pipeline.cpp api_ops.cpp
  DEPS core model device strokes)
