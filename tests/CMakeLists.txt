find_package(Catch2 REQUIRED)

add_library(plumbago_test_support STATIC support.cpp)
target_link_libraries(plumbago_test_support PUBLIC plumbago_internal Catch2::Catch2)
target_compile_options(plumbago_test_support PRIVATE ${PLB_WARNINGS})

# Each test program gets its own PoCL cache directory, so parallel ctest runs never race on it.
function(plb_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE plumbago_test_support Catch2::Catch2WithMain)
  target_compile_options(${name} PRIVATE ${PLB_WARNINGS})
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    ENVIRONMENT "POCL_CACHE_DIR=${CMAKE_BINARY_DIR}/pocl-cache/${name};PLUMBAGO_DEVICE=")
endfunction()

plb_test(test_device_vs_reference test_device_vs_reference.cpp)
plb_test(test_hard_cases test_hard_cases.cpp)
