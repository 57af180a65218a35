plb_layer(strokes
  SOURCES stroke.cpp markmaking.cpp stroke_json.cpp
  DEPS core model)
