plb_layer(strokes
  SOURCES stroke.cpp markmaking.cpp stroke_json.cpp draw_item.cpp
  DEPS core model)
