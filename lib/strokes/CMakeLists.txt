plb_layer(strokes
  SOURCES stroke.cpp markmaking.cpp stroke_kinds.cpp stroke_json.cpp draw_item.cpp svg.cpp
  DEPS core model)
