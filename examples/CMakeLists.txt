find_package(CLI11 REQUIRED)

add_executable(plumbago_cli plumbago.cpp swatch.cpp font.cpp image_cmd.cpp stroke_file.cpp render_cmd.cpp bench_cmd.cpp inspect_cmd.cpp)
set_target_properties(plumbago_cli PROPERTIES OUTPUT_NAME plumbago)
target_link_libraries(plumbago_cli PRIVATE plumbago CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_options(plumbago_cli PRIVATE ${PLB_WARNINGS})
install(TARGETS plumbago_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The short C example of the README.
add_executable(plumbago_hello_c c/hello.c)
target_link_libraries(plumbago_hello_c PRIVATE plumbago)
target_compile_options(plumbago_hello_c PRIVATE -Wall -Wextra -pedantic $<$<BOOL:${PLUMBAGO_WERROR}>:-Werror>)
