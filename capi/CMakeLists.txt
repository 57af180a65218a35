# The C API: one shim file per object over the layers of lib/ (entry.h holds the shape of an
# entry point).
plb_layer(capi
  SOURCES handles.cpp errors.cpp library.cpp device.cpp pencil.cpp paper.cpp batch.cpp strokes.cpp image.cpp render.cpp
  DEPS core model device strokes image scene)
