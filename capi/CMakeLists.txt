# The C API: one shim file per object over the layers of lib/ (entry.h holds the shape of an
# entry point, checks.cpp the argument checks several shims share).
plb_layer(capi
  SOURCES handles.cpp checks.cpp errors.cpp library.cpp device.cpp pencil.cpp paper.cpp batch.cpp strokes.cpp image.cpp render.cpp
  DEPS core model device strokes image scene)
