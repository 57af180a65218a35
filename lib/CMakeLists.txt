# The library in layers, each an object library that may use only the layers named in its
# DEPS (tests/layers_test.cmake checks the includes against the same list):
#   core     errors, geometry, projection, random, JSON helpers, image files
#   model    chapters 3-4 on the host: parameters, grades, tip, dabs, paper texture, scheduler
#   device   one Device interface; back ends in reference/ and opencl/ (they register in
#            device/CMakeLists.txt); papers and pencils
#   strokes  chapter 5: strokes, mark-making, the stroke JSON
#   image    4.4.2: photographs in pencil
#   scene    chapter 6: models, camera, visibility, analysis, tone charts, outline, shading
# capi/ (the C API) sits on top of them all; libplumbago is every layer's objects.
function(plb_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;LIBS" ${ARGN})
  add_library(plb_${name} OBJECT ${L_SOURCES})
  target_include_directories(plb_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/lib>
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)  # cl/shared.h, cl/model.cl: host and kernels share them
  target_compile_definitions(plb_${name} PUBLIC CL_TARGET_OPENCL_VERSION=120)
  target_compile_options(plb_${name} PRIVATE ${PLB_WARNINGS})
  set_target_properties(plb_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set(deps "")
  foreach(d IN LISTS L_DEPS)
    list(APPEND deps plb_${d})
  endforeach()
  target_link_libraries(plb_${name} PUBLIC ${deps} ${L_LIBS})
  set_property(GLOBAL APPEND PROPERTY PLB_LAYER_TARGETS plb_${name})
  string(REPLACE ";" "," allowed "${L_DEPS}")
  set_property(GLOBAL APPEND PROPERTY PLB_LAYER_RULES "${name}:${allowed}")
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(device)
add_subdirectory(strokes)
add_subdirectory(image)
add_subdirectory(scene)
