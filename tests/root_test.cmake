# The repository's root holds only the project's folders and files (docs/architecture.md names
# each): a fuzzer's crash-*, a render or any other stray output there fails. With git, the
# entries are those tracked or about to be (untracked and not ignored); without, the folder's
# entries less the build folder.
# -DSRC=<source root> -DBUILD=<build folder>
cmake_minimum_required(VERSION 3.25)
set(allowed .ci .gitignore CMakeLists.txt README.md capi cl cmake docs examples fuzz include lib
            pyproject.toml python tests tools)
find_program(GIT git)
set(entries "")
set(how "")
if(GIT AND EXISTS ${SRC}/.git)
  execute_process(COMMAND ${GIT} -C ${SRC} ls-files --cached --others --exclude-standard
                  OUTPUT_VARIABLE files RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "git ls-files failed in ${SRC}")
  endif()
  string(REGEX REPLACE "\n$" "" files "${files}")
  string(REPLACE "\n" ";" files "${files}")
  # and what git ignores there but for build folders and Python's caches: a fuzzer's crash-*
  # left at the root fails too, though .gitignore keeps it out of commits
  execute_process(COMMAND ${GIT} -C ${SRC} ls-files --others --ignored --exclude-standard --directory
                  OUTPUT_VARIABLE ignored RESULT_VARIABLE rc)
  string(REGEX REPLACE "\n$" "" ignored "${ignored}")
  string(REPLACE "\n" ";" ignored "${ignored}")
  list(FILTER ignored EXCLUDE REGEX "^(build[^/]*|__pycache__|\\.pytest_cache)/$|/.")
  foreach(f IN LISTS files ignored)
    string(REGEX REPLACE "/.*" "" top "${f}")
    list(APPEND entries "${top}")
  endforeach()
  set(how "tracked, or at the root and not a build folder")
else()
  file(GLOB entries LIST_DIRECTORIES true RELATIVE ${SRC} ${SRC}/* ${SRC}/.*)
  cmake_path(ABSOLUTE_PATH BUILD NORMALIZE OUTPUT_VARIABLE build)
  foreach(e IN LISTS entries)
    cmake_path(ABSOLUTE_PATH e BASE_DIRECTORY ${SRC} NORMALIZE OUTPUT_VARIABLE p)
    string(REGEX REPLACE "/$" "" p "${p}")
    string(REGEX REPLACE "/$" "" build "${build}")
    if(p STREQUAL build OR e STREQUAL ".git" OR e MATCHES "^build")  # .gitignore: /build*/
      list(REMOVE_ITEM entries "${e}")
    endif()
  endforeach()
  set(how "in the folder")
endif()
list(REMOVE_DUPLICATES entries)
set(stray "")
foreach(e IN LISTS entries)
  if(NOT e IN_LIST allowed)
    string(APPEND stray "\n  ${e}")
  endif()
endforeach()
foreach(a IN LISTS allowed)
  if(NOT a IN_LIST entries)
    message(FATAL_ERROR "the root has no ${a}: this test reads the wrong folder (${SRC})")
  endif()
endforeach()
if(stray)
  message(FATAL_ERROR "entries at the repository's root (${how}) that do not belong there:${stray}\n"
                      "move them into the folder they belong to, or delete them")
endif()
list(LENGTH entries n)
message(STATUS "the root holds its ${n} entries and nothing else")
