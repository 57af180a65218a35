# Every #include of the tree against the layers rule (docs/architecture.md, lib/CMakeLists.txt):
#   - a file of a layer (lib/<layer>/, capi/) includes its own headers and those of the layers
#     its DEPS name, and the public header; cl/ goes with model (model and every layer that
#     names it may include "cl/..."), and cl/'s files include only cl/;
#   - include/ and examples/ use only the public headers (plumbago/...);
#   - a source of tests/ or fuzz/ built into a program that links the library's internals
#     (plumbago_internal) may include any layer of lib/ (not capi/'s private headers); one
#     built only into programs that link the shared library alone, or into none, is held to
#     the public headers, as is every local header it includes (followed transitively);
#   - an include is found as the compiler finds it: beside the including file first ("../"
#     resolved), then in the program's own include folders, then as "<layer>/..."; one that
#     reaches another layer's folder by a relative path fails, since the build's per-layer
#     include folders (build/layers/<layer>/) could not stop it: name it "<layer>/...".
# Before the tree, the checker runs on a small tree of known faults written under WORK and must
# find each of them.
# -DSRC=<source root> -DWORK=<scratch folder> -DRULES=<build>/layers/rules.cmake (written at
# configure time by tests/CMakeLists.txt: PLB_LAYER_RULES, PLB_PROGRAM_SOURCES).
cmake_minimum_required(VERSION 3.25)
cmake_policy(SET CMP0007 NEW)

# ---- the rules ------------------------------------------------------------------------------
# Sets, in the caller, layers (names), folder_<l>, prefix_<l>, sees_<l>, for the layers of the
# build plus cl/.
macro(plb_read_layers rules)
  set(layers "")
  foreach(r IN LISTS ${rules})
    string(REPLACE "=" ";" f "${r}")
    list(GET f 0 n)
    list(GET f 1 folder_${n})
    list(GET f 2 prefix_${n})
    list(GET f 3 kernels)
    list(LENGTH f len)
    set(sees_${n} ${n})
    if(len GREATER 4)
      list(GET f 4 deps)
      if(deps)
        string(REPLACE "," ";" deps "${deps}")
        list(APPEND sees_${n} ${deps})
      endif()
    endif()
    if(kernels)
      list(APPEND sees_${n} cl)
    endif()
    list(APPEND layers ${n})
  endforeach()
  list(APPEND layers cl)
  set(folder_cl cl)
  set(prefix_cl cl)
  set(sees_cl cl)
endmacro()

# The layer whose folder (what = folder) holds `path` (relative to the root), or that an
# include spec names by its prefix (what = prefix: "core/errors.h" is core); "" for none. The
# longest match wins (a layer inside another's folder).
function(plb_layer_at what path out)
  set(best "")
  set(best_len 0)
  foreach(l IN LISTS layers)
    string(LENGTH "${${what}_${l}}/" n)
    string(SUBSTRING "${path}" 0 ${n} head)
    if(head STREQUAL "${${what}_${l}}/" AND n GREATER best_len)
      set(best ${l})
      set(best_len ${n})
    endif()
  endforeach()
  set(${out} "${best}" PARENT_SCOPE)
endfunction()

macro(plb_fail text)
  set_property(GLOBAL APPEND_STRING PROPERTY PLB_FAILURES "\n  ${text}")
endmacro()

# Checks the includes of `file` (absolute, under root) under a rule: `allowed` (the layers it may
# name, "public" for the public headers), `why` (said in a failure), `dirs` (the program's
# include folders). Local headers outside the layers are followed under the same rule.
function(plb_check_file root file allowed why dirs)
  get_property(done GLOBAL PROPERTY PLB_CHECKED)
  set(key "${file}|${why}")
  if(key IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY PLB_CHECKED "${key}")
  file(RELATIVE_PATH rel ${root} ${file})
  plb_layer_at(folder ${rel} own)
  get_filename_component(here ${file} DIRECTORY)
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^[ \t]*#[ \t]*include[ \t]*([\"<])([^\">]+)[\">]")
      continue()  # a macro include
    endif()
    set(quote ${CMAKE_MATCH_1})
    set(spec ${CMAKE_MATCH_2})
    string(STRIP "${line}" shown)
    set_property(GLOBAL APPEND PROPERTY PLB_COUNT x)
    set(found "")
    if(quote STREQUAL "\"")
      foreach(d IN ITEMS ${here} ${dirs})
        cmake_path(ABSOLUTE_PATH spec BASE_DIRECTORY ${d} NORMALIZE OUTPUT_VARIABLE cand)
        if(EXISTS ${cand} AND NOT IS_DIRECTORY ${cand})
          set(found ${cand})
          break()
        endif()
      endforeach()
    endif()
    set(uses "")  # the layer, or "public", that the include uses
    if(found)
      file(RELATIVE_PATH target ${root} ${found})
      plb_layer_at(folder ${target} in)
      if(target MATCHES "^\\.\\./")
        plb_fail("${rel}: ${shown} (outside the source tree)")
      elseif(in)
        if(NOT in STREQUAL own)
          plb_fail("${rel}: ${shown} (reaches ${folder_${in}}/ by a relative path: write \"${prefix_${in}}/...\")")
        endif()
      elseif(target MATCHES "^include/")
        set(uses public)
      elseif(own)
        plb_fail("${rel}: ${shown} (a layer includes only layers and the public header)")
      elseif(target MATCHES "^(tests|fuzz|examples)/")
        plb_check_file(${root} ${found} "${allowed}" "${why}" "${dirs}")
      else()
        plb_fail("${rel}: ${shown} (${target} is no header of a layer, a test or an example)")
      endif()
    else()
      plb_layer_at(prefix "${spec}" uses)
      if(NOT uses AND spec MATCHES "^plumbago/")
        set(uses public)
      elseif(NOT uses AND quote STREQUAL "\"")
        plb_fail("${rel}: ${shown} (found neither beside the file, nor in its program's folders, nor as a layer's header)")
      endif()
    endif()
    if(uses AND NOT uses IN_LIST allowed)
      plb_fail("${rel}: ${shown} (${why})")
    endif()
  endforeach()
endfunction()

# Checks the tree at root: rules (PLB_LAYER_RULES form) and programs (PLB_PROGRAM_SOURCES form:
# "<absolute source>=internal|public=<include folder>,...").
function(plb_check_tree root rules programs)
  plb_read_layers(${rules})
  set(internal public)
  foreach(l IN LISTS layers)  # the layers of lib/ and cl/, not capi/
    if(folder_${l} MATCHES "^lib/" OR l STREQUAL "cl")
      list(APPEND internal ${l})
    endif()
  endforeach()
  # which sources of tests/ and fuzz/ are internal, and their programs' include folders
  set(internal_sources "")
  set(public_sources "")
  foreach(p IN LISTS ${programs})
    string(REPLACE "=" ";" f "${p}")
    list(GET f 0 src)
    list(GET f 1 kind)
    list(GET f 2 d)
    string(REPLACE "," ";" d "${d}")
    string(MD5 id "${src}")
    list(APPEND dirs_${id} ${d})
    list(APPEND ${kind}_sources ${src})
  endforeach()
  # the layers' own files; every file under lib/ belongs to a layer
  file(GLOB_RECURSE all LIST_DIRECTORIES false RELATIVE ${root}
       ${root}/lib/* ${root}/capi/* ${root}/cl/* ${root}/include/* ${root}/examples/*
       ${root}/tests/* ${root}/fuzz/*)
  foreach(rel IN LISTS all)
    if(NOT rel MATCHES "\\.(h|hpp|c|cpp|cl)$")
      continue()
    endif()
    set(f ${root}/${rel})
    plb_layer_at(folder ${rel} own)
    if(own)
      set(allowed ${sees_${own}})
      if(NOT own STREQUAL "cl")
        list(APPEND allowed public)
      endif()
      string(REPLACE ";" ", " says "${sees_${own}}")
      plb_check_file(${root} ${f} "${allowed}" "layer ${own} may use: ${says}" "")
    elseif(rel MATCHES "^lib/")
      plb_fail("${rel}: in lib/ but in no layer's folder")
    elseif(rel MATCHES "^(include|examples)/")
      plb_check_file(${root} ${f} public "only the public headers" "")
    else()  # tests/, fuzz/
      string(MD5 id "${f}")
      if(f IN_LIST public_sources OR (rel MATCHES "\\.c(pp)?$" AND NOT f IN_LIST internal_sources))
        plb_check_file(${root} ${f} public "a program of the public API: only the public headers" "${dirs_${id}}")
      else()
        plb_check_file(${root} ${f} "${internal}" "a test of the internals may use the layers of lib/, not capi/" "${dirs_${id}}")
      endif()
    endif()
  endforeach()
endfunction()

# ---- the checker on a tree of known faults, each of which it must find -----------------------
set(fx ${WORK}/faults)
file(REMOVE_RECURSE ${fx})
set(fx_rules "low=lib/low=low=OFF=" "mid=lib/mid=mid=ON=low" "top=capi=capi=ON=low,mid")
set(fx_programs "${fx}/tests/inner.cpp=internal=" "${fx}/tests/outer.cpp=public=${fx}/tests/helpers")
file(WRITE ${fx}/lib/low/a.h "#pragma once\n#include \"low/b.h\"\n#include <vector>\n#include \"mid/m.h\"\n")
file(WRITE ${fx}/lib/low/b.h "  #  include \"../mid/m.h\"\n#include \"plumbago/plumbago.h\"\n")
file(WRITE ${fx}/lib/mid/m.h "#include \"cl/k.h\"\n#include \"../../tests/helpers/h.h\"\n#include \"nowhere.h\"\n")
file(WRITE ${fx}/lib/stray.h "\n")
file(WRITE ${fx}/cl/k.h "#include \"low/a.h\"\n")
file(WRITE ${fx}/capi/c.cpp "#include \"mid/m.h\"\n#include \"../lib/low/a.h\"\n")
file(WRITE ${fx}/examples/e.cpp "#include <plumbago/plumbago.h>\n#include <low/a.h>\n")
file(WRITE ${fx}/tests/helpers/h.h "#include \"mid/m.h\"\n")
file(WRITE ${fx}/tests/inner.cpp "#include \"mid/m.h\"\n#include \"helpers/h.h\"\n#include \"capi/c.h\"\n")
file(WRITE ${fx}/tests/outer.cpp "#include \"plumbago/plumbago.h\"\n#include \"h.h\"\n")
file(WRITE ${fx}/fuzz/f.cpp "#include \"../lib/low/a.h\"\n")
set_property(GLOBAL PROPERTY PLB_FAILURES "")
set_property(GLOBAL PROPERTY PLB_CHECKED "")
plb_check_tree(${fx} fx_rules fx_programs)
get_property(found GLOBAL PROPERTY PLB_FAILURES)
set(expected
  "lib/low/a.h: #include \"mid/m.h\" (layer low may use: low)"
  "lib/low/b.h: #  include \"../mid/m.h\" (reaches lib/mid/ by a relative path: write \"mid/...\")"
  "lib/mid/m.h: #include \"../../tests/helpers/h.h\" (a layer includes only layers and the public header)"
  "lib/mid/m.h: #include \"nowhere.h\" (found neither"
  "lib/stray.h: in lib/ but in no layer's folder"
  "cl/k.h: #include \"low/a.h\" (layer cl may use: cl)"
  "capi/c.cpp: #include \"../lib/low/a.h\" (reaches lib/low/"
  "examples/e.cpp: #include <low/a.h> (only the public headers)"
  "tests/inner.cpp: #include \"capi/c.h\" (a test of the internals"
  "tests/helpers/h.h: #include \"mid/m.h\" (a program of the public API"
  "fuzz/f.cpp: #include \"../lib/low/a.h\" (reaches lib/low/")
set(missed "")
foreach(e IN LISTS expected)
  string(FIND "${found}" "\n  ${e}" at)
  if(at EQUAL -1)
    string(APPEND missed "\n  ${e}")
  endif()
endforeach()
string(REGEX MATCHALL "\n  " lines_found "${found}")
list(LENGTH lines_found n_found)
list(LENGTH expected n_expected)
if(missed OR NOT n_found EQUAL n_expected)
  message(FATAL_ERROR "the checker missed faults of its test tree:${missed}\nit found:${found}")
endif()

# ---- the tree -------------------------------------------------------------------------------
include(${RULES})
set_property(GLOBAL PROPERTY PLB_FAILURES "")
set_property(GLOBAL PROPERTY PLB_CHECKED "")
set_property(GLOBAL PROPERTY PLB_COUNT "")
plb_check_tree(${SRC} PLB_LAYER_RULES PLB_PROGRAM_SOURCES)
get_property(failures GLOBAL PROPERTY PLB_FAILURES)
get_property(count GLOBAL PROPERTY PLB_COUNT)
list(LENGTH count count)
if(failures)
  message(FATAL_ERROR "includes that cross the layers:${failures}")
endif()
if(count LESS 300)
  message(FATAL_ERROR "only ${count} includes read: the tree or the pattern is not what this test expects")
endif()
message(STATUS "${count} includes of lib/, capi/, cl/, include/, examples/, tests/ and fuzz/ keep to the layers")
