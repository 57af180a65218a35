plb_layer(strokes
  SOURCES stroke.cpp markmaking.cpp stroke_kinds.cpp stroke_json.cpp draw_item.cpp svg.cpp polyline.cpp
  DEPS core model)
