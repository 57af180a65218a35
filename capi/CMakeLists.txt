# The C API: shims over the layers of lib/.
plb_layer(capi
  SOURCES capi.cpp handles.cpp
  DEPS core model device strokes image scene)
