plb_layer(image
  SOURCES image_pipeline.cpp metrics.cpp texture_metrics.cpp line_metrics.cpp image_ops.cpp tone_calibration.cpp
    image_edges.cpp image_drawn.cpp
  DEPS core model device strokes)
