# Kernels: real cl/ files turned into C++ strings at build time; each program names its files
# (lib/device/opencl/context.h).
set(PLB_CL_SOURCES ${PROJECT_SOURCE_DIR}/cl/shared.h
                   ${PROJECT_SOURCE_DIR}/cl/model.cl
                   ${PROJECT_SOURCE_DIR}/cl/dab.cl
                   ${PROJECT_SOURCE_DIR}/cl/readback.cl
                   ${PROJECT_SOURCE_DIR}/cl/triangle.h
                   ${PROJECT_SOURCE_DIR}/cl/raster.cl)
string(REPLACE ";" "|" PLB_CL_SOURCES_ARG "${PLB_CL_SOURCES}")
set(PLB_CL_EMBEDDED ${PROJECT_BINARY_DIR}/generated/cl_sources.cpp)
add_custom_command(
  OUTPUT ${PLB_CL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PLB_CL_EMBEDDED} "-DSOURCES=${PLB_CL_SOURCES_ARG}"
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedCL.cmake
  DEPENDS ${PLB_CL_SOURCES} ${PROJECT_SOURCE_DIR}/cmake/EmbedCL.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

plb_layer(device
  SOURCES device.cpp paper.cpp paper_io.cpp visibility.cpp
          reference/reference_device.cpp reference/reference_visibility.cpp
          opencl/context.cpp opencl/cl_device.cpp opencl/cl_paper.cpp opencl/cl_visibility.cpp
          ${PLB_CL_EMBEDDED}
  DEPS core model
  LIBS OpenCL::OpenCL)
