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
# The Python wheel (pyproject.toml, scikit-build-core): the library alone, installed as
# plumbago/libplumbago.so beside the package's modules, which load it from there.
option(PLUMBAGO_WHEEL "Build and install only the library, into the Python package" OFF)
if(PLUMBAGO_WHEEL)
  set(PLUMBAGO_BUILD_TESTS OFF)
  set(PLUMBAGO_BUILD_EXAMPLES OFF)
endif()
# Without OpenCL the library has the host reference alone (docs/architecture.md, back ends):
# no OpenCL headers or loader needed, "auto" opens the reference, "opencl..." is an error.
option(PLUMBAGO_OPENCL "Build the OpenCL back end" ON)
option(PLUMBAGO_FUZZ "Build the libFuzzer targets of fuzz/ (clang; everything under ASan and UBSan)" OFF)

include(GNUInstallDirs)

if(PLUMBAGO_OPENCL)
  set(CL_TARGET_OPENCL_VERSION 120)
  find_package(OpenCL REQUIRED)
endif()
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

# The fuzz build (.ci/fuzz, docs/robustness.md): every object instrumented for libFuzzer's
# coverage and checked by AddressSanitizer and UndefinedBehaviorSanitizer.
if(PLUMBAGO_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PLUMBAGO_FUZZ needs clang (libFuzzer): configure with "
                        "-DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++, as .ci/fuzz does")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---- version header -------------------------------------------------------------------------
configure_file(cmake/version.h.in ${CMAKE_CURRENT_BINARY_DIR}/include/plumbago/plumbago_version.h @ONLY)

# ---- the library: one object library per layer of lib/ (lib/CMakeLists.txt), then the C API -
add_subdirectory(lib)
add_subdirectory(capi)
get_property(PLB_LAYER_TARGETS GLOBAL PROPERTY PLB_LAYER_TARGETS)
set(PLB_OBJECTS "")
foreach(t IN LISTS PLB_LAYER_TARGETS)
  list(APPEND PLB_OBJECTS $<TARGET_OBJECTS:${t}>)
endforeach()

add_library(plumbago SHARED ${PLB_OBJECTS})
get_property(PLB_BACK_END_LIBS GLOBAL PROPERTY PLB_BACK_END_LIBS)  # lib/device/CMakeLists.txt
target_link_libraries(plumbago PRIVATE ${PLB_BACK_END_LIBS} OpenImageIO::OpenImageIO Threads::Threads
                      tinyobjloader::tinyobjloader)
target_include_directories(plumbago PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(plumbago PROPERTIES CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
if(NOT PLUMBAGO_WHEEL)
  # (the wheel's is one file without version links: a wheel holds no symlinks)
  set_target_properties(plumbago PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR})
endif()
# Only plb* symbols leave the shared library.
target_link_options(plumbago PRIVATE
  "LINKER:--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/plumbago.map")
set_property(TARGET plumbago APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/plumbago.map)

# Static archive of the same objects, for tests that reach the internals (reference, scheduler).
add_library(plumbago_internal STATIC ${PLB_OBJECTS})
target_link_libraries(plumbago_internal PUBLIC ${PLB_LAYER_TARGETS})

# ---- install and package files --------------------------------------------------------------
if(PLUMBAGO_WHEEL)
  # The wheel gets the library alone, in the package folder (ctypes loads it by path); no
  # headers, CMake package or tests.
  install(TARGETS plumbago LIBRARY DESTINATION plumbago)
  return()
endif()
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
# The pkg-config file finds its prefix from where it lies (${pcfiledir}), so the installed tree
# works where `cmake --install --prefix` put it and wherever it is moved; absolute install
# folders stay absolute.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
  set(PLB_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
  set(PLB_PC_LIBDIR "${CMAKE_INSTALL_FULL_LIBDIR}")
  set(PLB_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
else()
  file(RELATIVE_PATH up "/plb/${CMAKE_INSTALL_LIBDIR}/pkgconfig" "/plb")
  string(REGEX REPLACE "/$" "" up "${up}")
  set(PLB_PC_PREFIX "\${pcfiledir}/${up}")
  set(PLB_PC_LIBDIR "\${prefix}/${CMAKE_INSTALL_LIBDIR}")
  set(PLB_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file(cmake/plumbago.pc.in ${CMAKE_CURRENT_BINARY_DIR}/plumbago.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/plumbago.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
# The README and docs/ (README's links stay relative: docs/ lies beside it).
install(FILES README.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
install(DIRECTORY docs/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/docs)

if(PLUMBAGO_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PLUMBAGO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLUMBAGO_BUILD_TESTS OR PLUMBAGO_FUZZ)
  add_subdirectory(fuzz)
endif()
