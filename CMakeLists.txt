cmake_minimum_required(VERSION 3.25)
project(plumbago VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Graphite pencil rendering on OpenCL devices")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_C_STANDARD 99)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PLUMBAGO_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(PLUMBAGO_BUILD_TESTS "Build the Catch2 tests" ON)
option(PLUMBAGO_BUILD_EXAMPLES "Build the command-line program and examples" ON)

include(GNUInstallDirs)

set(CL_TARGET_OPENCL_VERSION 120)
find_package(OpenCL REQUIRED)
find_package(OpenImageIO REQUIRED)
# Debian 12's OpenImageIO config lists /usr/include/opencv4 even without OpenCV installed;
# drop include directories that do not exist so the imported target is usable.
foreach(tgt OpenImageIO::OpenImageIO OpenImageIO::OpenImageIO_Util)
  get_target_property(dirs ${tgt} INTERFACE_INCLUDE_DIRECTORIES)
  if(dirs)
    set(kept "")
    foreach(d IN LISTS dirs)
      if(EXISTS "${d}" OR d MATCHES "^\\$<")
        list(APPEND kept "${d}")
      endif()
    endforeach()
    set_target_properties(${tgt} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${kept}")
  endif()
endforeach()
find_package(tinyobjloader REQUIRED)   # the OBJ front end of the 3D renderer uses it
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)

set(PLB_WARNINGS -Wall -Wextra)
if(PLUMBAGO_WERROR)
  list(APPEND PLB_WARNINGS -Werror)
endif()

# ---- version header -------------------------------------------------------------------------
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/plumbago/plumbago_version.h @ONLY)

# ---- kernels: real .cl files turned into C++ strings at build time --------------------------
set(PLB_CL_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/cl/plumbago_common.cl
                   ${CMAKE_CURRENT_SOURCE_DIR}/cl/dab.cl
                   ${CMAKE_CURRENT_SOURCE_DIR}/cl/readback.cl
                   ${CMAKE_CURRENT_SOURCE_DIR}/cl/raster.cl)
string(REPLACE ";" "|" PLB_CL_SOURCES_ARG "${PLB_CL_SOURCES}")
set(PLB_CL_EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/generated/cl_sources.cpp)
add_custom_command(
  OUTPUT ${PLB_CL_EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${PLB_CL_EMBEDDED} "-DSOURCES=${PLB_CL_SOURCES_ARG}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedCL.cmake
  DEPENDS ${PLB_CL_SOURCES} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedCL.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

# ---- the library: an object library shared by libplumbago and the internal tests -----------
set(PLB_LIB_SOURCES
  lib/errors.cpp lib/params.cpp lib/grades.cpp lib/tip.cpp lib/paper_texture.cpp
  lib/dab.cpp lib/reference.cpp lib/scheduler.cpp lib/opencl_device.cpp lib/device.cpp
  lib/paper.cpp lib/image_io.cpp lib/image_pipeline.cpp lib/stroke.cpp lib/markmaking.cpp lib/stroke_json.cpp
  lib/json_util.cpp lib/mesh.cpp lib/view.cpp lib/visibility.cpp lib/render3d.cpp lib/scene_json.cpp
  lib/demo_models.cpp
  capi/capi.cpp capi/handles.cpp
  ${PLB_CL_EMBEDDED})
add_library(plumbago_objects OBJECT ${PLB_LIB_SOURCES})
target_include_directories(plumbago_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/lib>)
target_compile_definitions(plumbago_objects PUBLIC CL_TARGET_OPENCL_VERSION=120
                           PRIVATE PLB_BUILDING_LIBRARY)
target_compile_options(plumbago_objects PRIVATE ${PLB_WARNINGS})
set_target_properties(plumbago_objects PROPERTIES CXX_VISIBILITY_PRESET hidden
                      VISIBILITY_INLINES_HIDDEN ON)
target_link_libraries(plumbago_objects PUBLIC OpenCL::OpenCL OpenImageIO::OpenImageIO Threads::Threads
                      tinyobjloader::tinyobjloader
                      nlohmann_json::nlohmann_json)


add_library(plumbago SHARED $<TARGET_OBJECTS:plumbago_objects>)
target_link_libraries(plumbago PRIVATE OpenCL::OpenCL OpenImageIO::OpenImageIO Threads::Threads
                      tinyobjloader::tinyobjloader)
target_include_directories(plumbago PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(plumbago PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
# Only plb* symbols leave the shared library.
target_link_options(plumbago PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/plumbago.map")
set_property(TARGET plumbago APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/plumbago.map)

# Static archive of the same objects, for tests that reach the internals (reference, scheduler).
add_library(plumbago_internal STATIC $<TARGET_OBJECTS:plumbago_objects>)
target_link_libraries(plumbago_internal PUBLIC plumbago_objects)

# ---- install and package files --------------------------------------------------------------
install(TARGETS plumbago EXPORT plumbagoTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES include/plumbago/plumbago.h include/plumbago/plumbago.hpp
              ${CMAKE_CURRENT_BINARY_DIR}/include/plumbago/plumbago_version.h
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/plumbago)
install(EXPORT plumbagoTargets NAMESPACE plumbago::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/plumbago)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/plumbagoConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/plumbagoConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/plumbago)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/plumbagoConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/plumbagoConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/plumbagoConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/plumbago)
configure_file(cmake/plumbago.pc.in ${CMAKE_CURRENT_BINARY_DIR}/plumbago.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/plumbago.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

if(PLUMBAGO_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PLUMBAGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
