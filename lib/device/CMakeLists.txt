# Kernels: real .cl files turned into C++ strings at build time.
set(PLB_CL_SOURCES ${PROJECT_SOURCE_DIR}/cl/model.cl
                   ${PROJECT_SOURCE_DIR}/cl/dab.cl
                   ${PROJECT_SOURCE_DIR}/cl/readback.cl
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
  SOURCES device.cpp paper.cpp opencl/opencl_device.cpp ${PLB_CL_EMBEDDED}
  DEPS core model
  LIBS OpenCL::OpenCL)
