# The library in layers, each an object library that may use only the layers named in its
# DEPS:
#   core     errors, geometry, projection, random, JSON helpers, image files
#   model    chapters 3-4 on the host: parameters, grades, tip, dabs, paper texture, scheduler
#   device   one Device interface; back ends in reference/ and opencl/ (they register in
#            device/CMakeLists.txt); papers and pencils
#   strokes  chapter 5: strokes, mark-making, the stroke JSON
#   image    4.4.2: photographs in pencil
#   scene    chapter 6: models, camera, visibility, analysis, tone charts, outline, shading
# capi/ (the C API) sits on top of them all; libplumbago is every layer's objects.
#
# The build holds the rule: a layer's include path is not lib/ but its own folder of the build
# tree, build/layers/<layer>/, which holds one link per layer it may use (itself and its DEPS,
# lib/<dep> each), so `#include "scene/render.h"` in a layer below scene finds no file. DEPS
# must name the layers of its DEPS too (a header of device includes model's), so the layers
# a target sees through its DEPS are exactly those it names. cl/ (the files host and kernels
# share, included as "cl/shared.h") goes with model, whose headers include it: model and every
# layer that names model see cl/, core does not. tests/layers_test.cmake checks the same rule
# on every include of the tree, relative ones too.
set(PLB_KERNEL_LAYER model)
function(plb_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;DEPS;LIBS" ${ARGN})
  # the layer's folder as includes name it: lib/core is "core", capi is "capi"
  if(CMAKE_CURRENT_SOURCE_DIR MATCHES "^${PROJECT_SOURCE_DIR}/lib/")
    file(RELATIVE_PATH prefix ${PROJECT_SOURCE_DIR}/lib ${CMAKE_CURRENT_SOURCE_DIR})
  else()
    file(RELATIVE_PATH prefix ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
  set_property(GLOBAL PROPERTY PLB_LAYER_PREFIX_${name} ${prefix})
  set_property(GLOBAL PROPERTY PLB_LAYER_DIR_${name} ${CMAKE_CURRENT_SOURCE_DIR})
  set(seen ${name})
  foreach(d IN LISTS L_DEPS)
    get_property(declared GLOBAL PROPERTY PLB_LAYER_DEPS_${d} SET)
    if(NOT declared)
      message(FATAL_ERROR "layer ${name}: DEPS names ${d}, which is no layer declared before it")
    endif()
    get_property(below GLOBAL PROPERTY PLB_LAYER_DEPS_${d})
    foreach(b IN LISTS below)
      if(NOT b IN_LIST L_DEPS)
        message(FATAL_ERROR "layer ${name}: DEPS names ${d}, which uses ${b}; name ${b} too")
      endif()
    endforeach()
    list(APPEND seen ${d})
  endforeach()
  set_property(GLOBAL PROPERTY PLB_LAYER_DEPS_${name} "${L_DEPS}")
  set(stage ${PROJECT_BINARY_DIR}/layers/${name})
  file(REMOVE_RECURSE ${stage})
  set(links "")
  foreach(l IN LISTS seen)
    get_property(p GLOBAL PROPERTY PLB_LAYER_PREFIX_${l})
    get_property(dir GLOBAL PROPERTY PLB_LAYER_DIR_${l})
    list(APPEND links "${p}=${dir}")
  endforeach()
  list(SORT links)  # a layer's folder before any layer inside it, which its link then covers
  foreach(link IN LISTS links)
    string(REPLACE "=" ";" link "${link}")
    list(GET link 0 p)
    list(GET link 1 dir)
    if(NOT EXISTS ${stage}/${p})
      get_filename_component(parent ${stage}/${p} DIRECTORY)
      file(MAKE_DIRECTORY ${parent})
      file(CREATE_LINK ${dir} ${stage}/${p} SYMBOLIC)
    endif()
  endforeach()
  set(kernels OFF)
  if(PLB_KERNEL_LAYER IN_LIST seen)
    file(CREATE_LINK ${PROJECT_SOURCE_DIR}/cl ${stage}/cl SYMBOLIC)
    set(kernels ON)
  endif()
  add_library(plb_${name} OBJECT ${L_SOURCES})
  target_include_directories(plb_${name} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
    $<BUILD_INTERFACE:${stage}>)
  target_compile_definitions(plb_${name} PUBLIC CL_TARGET_OPENCL_VERSION=120)
  target_compile_options(plb_${name} PRIVATE ${PLB_WARNINGS})
  set_target_properties(plb_${name} PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  set(deps "")
  foreach(d IN LISTS L_DEPS)
    list(APPEND deps plb_${d})
  endforeach()
  target_link_libraries(plb_${name} PUBLIC ${deps} ${L_LIBS})
  set_property(GLOBAL APPEND PROPERTY PLB_LAYER_TARGETS plb_${name})
  # for tests/layers_test.cmake: name, folder from the source root, include prefix, what it sees
  file(RELATIVE_PATH folder ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  string(REPLACE ";" "," allowed "${L_DEPS}")
  set_property(GLOBAL APPEND PROPERTY PLB_LAYER_RULES "${name}=${folder}=${prefix}=${kernels}=${allowed}")
endfunction()

add_subdirectory(core)
add_subdirectory(model)
add_subdirectory(device)
add_subdirectory(strokes)
add_subdirectory(image)
add_subdirectory(scene)
