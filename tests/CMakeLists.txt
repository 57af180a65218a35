find_package(Catch2 REQUIRED)

add_library(plumbago_test_support STATIC support.cpp)
target_link_libraries(plumbago_test_support PUBLIC plumbago_internal Catch2::Catch2)
target_compile_options(plumbago_test_support PRIVATE ${PLB_WARNINGS})

# Where the tests' PoCL caches live, one folder per test program under it. The sanitizer stage of
# CI points it at the plain build's (.ci/sanitizers): the kernels are the same, so its tests find
# them built instead of compiling each program again under AddressSanitizer's allocator.
set(PLUMBAGO_TEST_POCL_CACHE "${CMAKE_BINARY_DIR}/pocl-cache" CACHE PATH "folder of the tests' PoCL caches")

# A build without OpenCL (-DPLUMBAGO_OPENCL=OFF, .ci/no-opencl) runs every test that does not
# need it. A Catch2 program's cases tagged [opencl] are left out of its run and registered apart
# as <test>_opencl, disabled; tests that need OpenCL throughout are registered disabled. ctest
# lists both as not run ("Disabled", label needs_opencl), never as passed.
function(plb_needs_opencl)
  if(NOT PLUMBAGO_OPENCL)
    set_tests_properties(${ARGN} PROPERTIES DISABLED ON LABELS needs_opencl)
  endif()
endfunction()
# Registers test `name` running Catch2 program `exe` (arguments after it; its source is
# exe.cpp), as said above.
function(plb_catch name exe)
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${exe}.cpp tagged REGEX "\\[opencl\\]")
  file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${exe}.cpp cases REGEX "^TEST_CASE\\(")
  list(LENGTH tagged n_tagged)
  list(LENGTH cases n_cases)
  if(PLUMBAGO_OPENCL OR n_tagged EQUAL 0)
    add_test(NAME ${name} COMMAND ${exe} ${ARGN})
  elseif(n_tagged EQUAL n_cases)  # every case: the program needs OpenCL
    add_test(NAME ${name} COMMAND ${exe} ${ARGN})
    plb_needs_opencl(${name})
  else()
    add_test(NAME ${name} COMMAND ${exe} ${ARGN} "~[opencl]")
    add_test(NAME ${name}_opencl COMMAND ${exe} "[opencl]")
    plb_needs_opencl(${name}_opencl)
  endif()
endfunction()

# A Catch2 program `name` built from the sources after `library`, which it links:
# plumbago_test_support (the internals) or plumbago (the public headers through the shared library
# alone). Each program gets its own PoCL cache directory, so parallel ctest runs never race on it.
# The public tests' fixture device is "opencl", or $PLB_TEST_DEVICE: the reference in a build
# without OpenCL (also for the internal tests that open a device through the C API, such as
# test_image_drawn).
function(plb_catch_program name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} Catch2::Catch2WithMain)
  target_compile_options(${name} PRIVATE ${PLB_WARNINGS})
  plb_catch(${name} ${name})
  set(env "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/${name}" "PLUMBAGO_DEVICE=")
  if(NOT PLUMBAGO_OPENCL)
    list(APPEND env "PLB_TEST_DEVICE=reference")
  endif()
  set_tests_properties(${name} PROPERTIES WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR} ENVIRONMENT "${env}")
endfunction()
function(plb_test name)
  plb_catch_program(${name} plumbago_test_support ${ARGN})
endfunction()
function(plb_public_test name)
  plb_catch_program(${name} plumbago ${ARGN})
endfunction()

plb_test(test_device_vs_reference test_device_vs_reference.cpp)
plb_test(test_hard_cases test_hard_cases.cpp)
plb_test(test_io test_io.cpp)
target_compile_definitions(test_io PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")  # a fuzzing seed it reads
plb_test(test_files test_files.cpp)
plb_test(test_ranges test_ranges.cpp)
plb_test(test_scheduler test_scheduler.cpp)
plb_test(test_paper_texture test_paper_texture.cpp)
# the definition per cell must round as the library does: no fused multiply-adds
set_source_files_properties(test_paper_texture.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
plb_test(test_tools test_tools.cpp)
plb_test(test_strokes test_strokes.cpp)
plb_test(test_render3d test_render3d.cpp)
plb_test(test_line_choice test_line_choice.cpp)
target_compile_definitions(test_line_choice PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
plb_test(test_scene test_scene.cpp)
plb_test(test_accuracy test_accuracy.cpp)
plb_test(test_metrics test_metrics.cpp)
plb_test(test_image_drawn test_image_drawn.cpp)
plb_test(test_look test_look.cpp)
target_compile_definitions(test_look PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# stability under every mode: the core hard cases again, with each paper in an approximate mode
foreach(mode sparse:2 sparse:16)
  string(REPLACE ":" "_" tag ${mode})
  plb_catch(test_hard_cases_${tag} test_hard_cases)
  set_tests_properties(test_hard_cases_${tag} PROPERTIES ENVIRONMENT
    "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/test_hard_cases_${tag};PLUMBAGO_DEVICE=;PLB_TEST_ACCURACY=${mode}")
endforeach()
# the OpenCL papers in the device's own buffers (filled) instead of host memory on a CPU device
add_test(NAME test_device_vs_reference_device_buffers COMMAND test_device_vs_reference)
set_tests_properties(test_device_vs_reference_device_buffers PROPERTIES ENVIRONMENT
  "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/test_device_vs_reference_db;PLUMBAGO_DEVICE=;PLUMBAGO_CL_HOST_FIELDS=0")
plb_needs_opencl(test_device_vs_reference_device_buffers)
target_compile_definitions(test_render3d PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_definitions(test_scene PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OpenCL's program builds and its missing platform: built only with OpenCL. Without it the
# program is still declared (the layers test reads what it links) but never built.
add_executable(test_errors test_errors.cpp)
target_link_libraries(test_errors PRIVATE plumbago_test_support Catch2::Catch2WithMain)
target_compile_options(test_errors PRIVATE ${PLB_WARNINGS})
if(NOT PLUMBAGO_OPENCL)
  set_target_properties(test_errors PROPERTIES EXCLUDE_FROM_ALL ON)
endif()
add_test(NAME test_errors COMMAND test_errors "~[noplatform]")
set_tests_properties(test_errors PROPERTIES ENVIRONMENT
  "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/test_errors;PLUMBAGO_DEVICE=")
# The no-platform case runs on its own, with OpenCL's vendor folder pointed at an empty one.
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/no-opencl-vendors)
add_test(NAME test_no_platform COMMAND test_errors "[noplatform]")
set_tests_properties(test_no_platform PROPERTIES ENVIRONMENT
  "OCL_ICD_VENDORS=${CMAKE_BINARY_DIR}/no-opencl-vendors;OPENCL_VENDOR_PATH=${CMAKE_BINARY_DIR}/no-opencl-vendors;PLUMBAGO_DEVICE=")
plb_needs_opencl(test_errors test_no_platform)

# The C API tests use only the public header and the shared library.
plb_public_test(test_capi test_capi.cpp)
plb_public_test(test_threads test_threads.cpp)
target_compile_definitions(test_capi PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Strokes as data and image options through the public header and the shared library.
plb_public_test(test_strokes_data test_strokes_data.cpp)
# Devices released at exit, after the per-thread error state is gone (found by fuzzing); under
# .ci/sanitizers AddressSanitizer checks that nothing freed is touched.
add_executable(test_exit_release exit_release.cpp)
target_link_libraries(test_exit_release PRIVATE plumbago Threads::Threads)
target_compile_options(test_exit_release PRIVATE ${PLB_WARNINGS})
add_test(NAME test_exit_release COMMAND test_exit_release)
set_tests_properties(test_exit_release PROPERTIES ENVIRONMENT "PLUMBAGO_DEVICE=reference")

# The public header is C99: compile a C program with -pedantic -Werror and run it.
add_executable(test_c99 c99_api.c)
target_link_libraries(test_c99 PRIVATE plumbago)
set_target_properties(test_c99 PROPERTIES C_STANDARD 99 C_STANDARD_REQUIRED ON C_EXTENSIONS OFF)
target_compile_options(test_c99 PRIVATE -std=c99 -pedantic -Wall -Wextra -Werror)
add_test(NAME test_c99 COMMAND test_c99)
set_tests_properties(test_c99 PROPERTIES ENVIRONMENT
  "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/test_c99;PLUMBAGO_DEVICE=reference")

# The parameter docs are generated from the table that validates the setters: they must match,
# and each range, printed in its type, is what the setters (model/params.h) accept.
add_executable(test_docs test_docs.cpp)
target_link_libraries(test_docs PRIVATE plumbago_internal Catch2::Catch2WithMain)
target_compile_options(test_docs PRIVATE ${PLB_WARNINGS})
target_compile_definitions(test_docs PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME test_docs COMMAND test_docs)

# The command line: the swatch sheet is written, devices are listed, bad arguments exit 2.
if(PLUMBAGO_BUILD_EXAMPLES)
  set(PLB_CLI_ENV "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/cli;PLUMBAGO_DEVICE=")
  add_test(NAME cli_swatch COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:plumbago_cli> -DSRC=${PROJECT_SOURCE_DIR}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.cmake)
  set_tests_properties(cli_swatch PROPERTIES ENVIRONMENT "${PLB_CLI_ENV}")
  # every option each --help lists: a bad value fails with a message, a test uses it
  add_test(NAME cli_options COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:plumbago_cli> -DSRC=${PROJECT_SOURCE_DIR}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-options -P ${CMAKE_CURRENT_SOURCE_DIR}/cli_options_test.cmake)
  set_tests_properties(cli_options PROPERTIES ENVIRONMENT "${PLB_CLI_ENV}")
  plb_needs_opencl(cli_swatch cli_options)  # `bench` measures the OpenCL device
  add_test(NAME example_c COMMAND plumbago_hello_c ${CMAKE_CURRENT_BINARY_DIR}/hello.png)
  set_tests_properties(example_c PROPERTIES ENVIRONMENT "${PLB_CLI_ENV};PLUMBAGO_DEVICE=reference"
                       PASS_REGULAR_EXPRESSION "wrote .*hello.png")
endif()

# The Python package (python/plumbago) from the source tree against this build's library, and
# its pytest tests; the batch tests need dask and are skipped without it (.ci/python runs them
# all from an installed wheel). The python3 first on PATH is the one .ci/install-deps gives
# numpy and pytest.
find_program(PLB_PYTHON python3)
if(PLB_PYTHON)
  add_test(NAME python_package COMMAND ${PLB_PYTHON} -m pytest -q -p no:cacheprovider
           ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(python_package PROPERTIES ENVIRONMENT
    "PLUMBAGO_LIBRARY=$<TARGET_FILE:plumbago>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python;PYTHONDONTWRITEBYTECODE=1;POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/python;PLUMBAGO_DEVICE=")
  plb_needs_opencl(python_package)  # its fixtures open "opencl" (.ci/python runs it all)
endif()

# No file in lib/ or capi/ over 450 lines, no function in lib/ over 80 (data tables excepted).
if(PLB_PYTHON)
  add_test(NAME source_sizes COMMAND ${PLB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/source_size_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(source_sizes PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1")
endif()

# The accuracy plot (docs/images/accuracy.png) drawn from the bench's JSON with matplotlib.
if(PLB_PYTHON)
  add_test(NAME plot_accuracy COMMAND ${PLB_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/plot_test.py ${PROJECT_SOURCE_DIR})
  set_tests_properties(plot_accuracy PROPERTIES ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endif()

# Strokes as SVG: parsed, counted and rasterised (rsvg-convert, from librsvg2-bin).
if(PLB_PYTHON AND PLUMBAGO_BUILD_EXAMPLES)
  find_program(PLB_RSVG rsvg-convert)
  add_test(NAME cli_svg COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:plumbago_cli> -DSRC=${PROJECT_SOURCE_DIR}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/svg -DPYTHON=${PLB_PYTHON} -DRSVG=${PLB_RSVG}
           -P ${CMAKE_CURRENT_SOURCE_DIR}/svg_test.cmake)
  set_tests_properties(cli_svg PROPERTIES ENVIRONMENT "${PLB_CLI_ENV}")
endif()

# Install rules, the exported CMake package and the pkg-config file, used from outside.
add_test(NAME install_consumer COMMAND ${CMAKE_COMMAND} -DBUILD=${CMAKE_BINARY_DIR}
         -DSRC=${CMAKE_CURRENT_SOURCE_DIR} -DCC=${CMAKE_C_COMPILER} -DCLI=${PLUMBAGO_BUILD_EXAMPLES}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/install_test.cmake)
set_tests_properties(install_consumer PROPERTIES RUN_SERIAL ON ENVIRONMENT
  "POCL_CACHE_DIR=${PLUMBAGO_TEST_POCL_CACHE}/install;PLUMBAGO_DEVICE=")
plb_needs_opencl(install_consumer)  # the installed `bench` measures the OpenCL device

# Only plb* symbols leave the shared library.
add_test(NAME exported_symbols COMMAND ${CMAKE_COMMAND} -DLIB=$<TARGET_FILE:plumbago>
         -P ${CMAKE_CURRENT_SOURCE_DIR}/symbols_test.cmake)

# Renders are byte-identical to the images stored before the layout change (issue 15).
if(PLUMBAGO_BUILD_EXAMPLES)
  add_test(NAME golden_renders COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:plumbago_cli> -DSRC=${PROJECT_SOURCE_DIR}
           -DWORK=${CMAKE_CURRENT_BINARY_DIR}/golden -P ${CMAKE_CURRENT_SOURCE_DIR}/golden_test.cmake)
  set_tests_properties(golden_renders PROPERTIES ENVIRONMENT "${PLB_CLI_ENV}")
  plb_needs_opencl(golden_renders)  # most stored images are PoCL's renders
endif()

# The layers of lib/ use only the layers below them; examples and the programs of the public
# API use only the public headers; tests of the internals use lib/'s layers, not capi/. The
# rules are the build's: each layer's DEPS, and which library each program of tests/ and fuzz/
# links, written into layers/rules.cmake once every folder is configured.
function(plb_write_layer_rules file)
  get_property(rules GLOBAL PROPERTY PLB_LAYER_RULES)
  set(programs "")
  foreach(dir tests fuzz)
    get_property(targets DIRECTORY ${PROJECT_SOURCE_DIR}/${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t IN LISTS targets)
      # internal when it links plumbago_internal or a layer, directly or through a library here
      set(kind public)
      set(todo ${t})
      set(seen "")
      while(todo)
        list(POP_FRONT todo one)
        if(one IN_LIST seen OR NOT TARGET ${one})
          continue()
        endif()
        list(APPEND seen ${one})
        if(one STREQUAL "plumbago_internal" OR one MATCHES "^plb_")
          set(kind internal)
          break()
        endif()
        get_target_property(imported ${one} IMPORTED)
        if(NOT imported)
          get_target_property(links ${one} LINK_LIBRARIES)
          if(links)
            list(APPEND todo ${links})
          endif()
        endif()
      endwhile()
      get_target_property(srcs ${t} SOURCES)
      get_target_property(base ${t} SOURCE_DIR)
      get_target_property(incs ${t} INCLUDE_DIRECTORIES)
      if(NOT incs)
        set(incs "")
      endif()
      string(REPLACE ";" "," incs "${incs}")
      foreach(s IN LISTS srcs)
        cmake_path(ABSOLUTE_PATH s BASE_DIRECTORY ${base} NORMALIZE)
        list(APPEND programs "${s}=${kind}=${incs}")
      endforeach()
    endforeach()
  endforeach()
  file(WRITE ${file} "# Written by tests/CMakeLists.txt for tests/layers_test.cmake.\n"
       "set(PLB_LAYER_RULES \"${rules}\")\nset(PLB_PROGRAM_SOURCES \"${programs}\")\n")
endfunction()
cmake_language(DEFER DIRECTORY ${PROJECT_SOURCE_DIR} CALL plb_write_layer_rules ${CMAKE_BINARY_DIR}/layers/rules.cmake)
add_test(NAME layers COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/layers
         -DRULES=${CMAKE_BINARY_DIR}/layers/rules.cmake -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.cmake)
# The repository's root holds only what belongs there: no fuzzer artefacts, no stray outputs.
add_test(NAME root_entries COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DBUILD=${CMAKE_BINARY_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/root_test.cmake)

# docs/architecture.md names only what exists: its files and folders, functions, constants and
# record fields, and every folder of the root.
add_test(NAME docs_index COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/docs_index_test.cmake)

# The render report's table against plumbago.h's struct, the Python Structure and the JSON form.
plb_test(test_names test_names.cpp)
plb_test(test_report_table test_report_table.cpp)
target_compile_definitions(test_report_table PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# The C++ wrapper covers every function of the C API.
add_test(NAME wrapper_coverage COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/wrapper_coverage_test.cmake)
plb_public_test(test_wrapper test_wrapper.cpp)
plb_test(test_smooth test_smooth.cpp)
target_compile_definitions(test_smooth PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# OBJ as people write it (issue 12): faces with holes, up axes, material edges.
plb_test(test_obj test_obj.cpp)
target_compile_definitions(test_obj PRIVATE PLB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The longest tests start first (COST: seconds in a plain build on CI's machine, roughly): on a
# clean clone ctest has no timings of its own and would start them in the order above, leaving
# one core idle at the end while the last long one runs.
foreach(t_cost cli_options=90 cli_swatch=70 test_look=45 test_ranges=40 golden_renders=25)
  string(REPLACE "=" ";" t_cost ${t_cost})
  list(GET t_cost 0 t)
  list(GET t_cost 1 cost)
  if(TEST ${t})
    set_tests_properties(${t} PROPERTIES COST ${cost})
  endif()
endforeach()

# The tests' cache on disk of tone value charts is the build's own, not the user's: they share
# it, as one user's processes do (each test that needs another sets its own).
get_property(plb_all_tests DIRECTORY PROPERTY TESTS)
foreach(t IN LISTS plb_all_tests)
  set_property(TEST ${t} APPEND PROPERTY ENVIRONMENT "PLUMBAGO_CACHE_DIR=${CMAKE_BINARY_DIR}/plumbago-cache")
endforeach()
