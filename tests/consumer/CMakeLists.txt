# A project outside Plumbago that finds the installed package, as a user's would.
cmake_minimum_required(VERSION 3.25)
project(plumbago_consumer C)
find_package(plumbago 0 REQUIRED CONFIG)
add_executable(consumer main.c)
target_link_libraries(consumer PRIVATE plumbago::plumbago)
