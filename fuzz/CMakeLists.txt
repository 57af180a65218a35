# Fuzz targets (docs/robustness.md), one per input the library reads: OBJ models, scene JSON,
# stroke files, image files, and sequences of C API calls. Each target's entry function is
# built twice: as a libFuzzer program (fuzz_<target>) when PLUMBAGO_FUZZ is on, and, in every
# build with tests, as a replay program (fuzz_replay_<target>) that runs the stored corpus and
# crash inputs as the ctest test fuzz_replay_<target>.
set(PLB_FUZZ_TARGETS obj scene ranges strokes image capi)

function(plb_fuzz_program name target)
  add_executable(${name} fuzz_${target}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE plumbago_internal nlohmann_json::nlohmann_json)
  target_compile_options(${name} PRIVATE ${PLB_WARNINGS})
  if(target STREQUAL "capi")
    target_sources(${name} PRIVATE c_calls.c)
  endif()
  if(target STREQUAL "strokes")  # the command line's stroke-file reader
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples/stroke_file.cpp)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/examples)
  endif()
endfunction()

foreach(t IN LISTS PLB_FUZZ_TARGETS)
  if(PLUMBAGO_FUZZ)
    plb_fuzz_program(fuzz_${t} ${t})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    if(t STREQUAL "obj" OR t STREQUAL "scene" OR t STREQUAL "ranges")
      target_sources(fuzz_${t} PRIVATE tinyobj_impl.cpp)
    endif()
  endif()
  if(PLUMBAGO_BUILD_TESTS)
    plb_fuzz_program(fuzz_replay_${t} ${t} replay_main.cpp)
    add_test(NAME fuzz_replay_${t} COMMAND fuzz_replay_${t}
             ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t} ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${t})
    # no chart cache on disk: each input is run as if it were the first
    set_tests_properties(fuzz_replay_${t} PROPERTIES TIMEOUT 300 ENVIRONMENT "PLUMBAGO_DEVICE=reference;PLUMBAGO_CACHE_DIR=off")
  endif()
endforeach()
