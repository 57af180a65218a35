find_package(CLI11 REQUIRED)

add_executable(plumbago_cli plumbago.cpp swatch.cpp labels.cpp image_cmd.cpp stroke_file.cpp render_cmd.cpp bench_cmd.cpp inspect_cmd.cpp
               cli_paths.cpp output_options.cpp)
set_target_properties(plumbago_cli PROPERTIES OUTPUT_NAME plumbago)
# OpenImageIO draws the swatch sheet's labels (ImageBufAlgo::render_text)
target_link_libraries(plumbago_cli PRIVATE plumbago CLI11::CLI11 nlohmann_json::nlohmann_json OpenImageIO::OpenImageIO)
target_compile_options(plumbago_cli PRIVATE ${PLB_WARNINGS})

# The installed program finds the library and the bundled scenes relative to itself, so an
# install works under any prefix and after being moved. Absolute install folders stay absolute.
if(IS_ABSOLUTE "${CMAKE_INSTALL_LIBDIR}")
  set(PLB_RPATH "${CMAKE_INSTALL_FULL_LIBDIR}")
else()
  file(RELATIVE_PATH lib_from_bin "/plb/${CMAKE_INSTALL_BINDIR}" "/plb/${CMAKE_INSTALL_LIBDIR}")
  set(PLB_RPATH "$ORIGIN/${lib_from_bin}")
endif()
set(PLB_SCENES_INSTALL_DIR ${CMAKE_INSTALL_DATADIR}/plumbago/scenes)
if(IS_ABSOLUTE "${CMAKE_INSTALL_DATADIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_BINDIR}")
  set(PLB_SCENES_FROM_BIN "${CMAKE_INSTALL_FULL_DATADIR}/plumbago/scenes")
  set(PLB_SCENES_STAGE ${CMAKE_BINARY_DIR}/share/plumbago/scenes)
else()
  file(RELATIVE_PATH PLB_SCENES_FROM_BIN "/plb/${CMAKE_INSTALL_BINDIR}" "/plb/${PLB_SCENES_INSTALL_DIR}")
  set(PLB_SCENES_STAGE ${CMAKE_CURRENT_BINARY_DIR}/${PLB_SCENES_FROM_BIN})
endif()
set_target_properties(plumbago_cli PROPERTIES INSTALL_RPATH "${PLB_RPATH}")
# The build tree's program finds them staged in the build tree as in an install
# (build/share/plumbago/scenes); with an absolute DATADIR it is told that folder too.
cmake_path(NORMAL_PATH PLB_SCENES_STAGE)
target_compile_definitions(plumbago_cli PRIVATE PLB_SCENES_FROM_BIN="${PLB_SCENES_FROM_BIN}")
if(IS_ABSOLUTE "${PLB_SCENES_FROM_BIN}")
  target_compile_definitions(plumbago_cli PRIVATE PLB_SCENES_BUILD_DIR="${PLB_SCENES_STAGE}")
endif()
install(TARGETS plumbago_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

file(GLOB PLB_SCENE_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.json
     ${CMAKE_CURRENT_SOURCE_DIR}/scenes/*.obj)
set(staged "")
foreach(f IN LISTS PLB_SCENE_FILES)
  get_filename_component(n ${f} NAME)
  add_custom_command(OUTPUT ${PLB_SCENES_STAGE}/${n} DEPENDS ${f}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${PLB_SCENES_STAGE}/${n})
  list(APPEND staged ${PLB_SCENES_STAGE}/${n})
endforeach()
add_custom_target(plumbago_scenes ALL DEPENDS ${staged})
add_dependencies(plumbago_cli plumbago_scenes)
install(FILES ${PLB_SCENE_FILES} DESTINATION ${PLB_SCENES_INSTALL_DIR})

# The short C example of the README.
add_executable(plumbago_hello_c c/hello.c)
target_link_libraries(plumbago_hello_c PRIVATE plumbago)
target_compile_options(plumbago_hello_c PRIVATE -Wall -Wextra -pedantic $<$<BOOL:${PLUMBAGO_WERROR}>:-Werror>)
