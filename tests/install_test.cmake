# Installs the build into a scratch prefix and moves it (an install must not depend on where it
# was put), then uses it from outside as a user would: a C program built with pkg-config and cc,
# one built with find_package(plumbago), and the installed plumbago drawing a bundled scene
# with / as its working directory.
# -DBUILD=<build dir> -DSRC=<tests dir> -DCC=<C compiler> -DCLI=<ON when the program is built>
set(T ${BUILD}/install-test)
file(REMOVE_RECURSE ${T})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${T}/installed RESULT_VARIABLE rc OUTPUT_QUIET)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "install failed")
endif()
file(RENAME ${T}/installed ${T}/moved)
set(prefix ${T}/moved)

function(check_run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (exit ${rc}):\n${ARGN}\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()

file(GLOB so ${prefix}/lib*/libplumbago.so.0 ${prefix}/lib/*/libplumbago.so.0)
if(NOT so)
  message(FATAL_ERROR "libplumbago.so.0 (SOVERSION = major) not installed")
endif()

# pkg-config: the file finds the moved prefix from where it lies
file(GLOB pc ${prefix}/lib*/pkgconfig/plumbago.pc ${prefix}/lib/*/pkgconfig/plumbago.pc)
if(NOT pc)
  message(FATAL_ERROR "no plumbago.pc installed")
endif()
get_filename_component(pcdir ${pc} DIRECTORY)
set(pkg ${CMAKE_COMMAND} -E env PKG_CONFIG_PATH=${pcdir} pkg-config)
check_run("pkg-config" ${pkg} --cflags --libs plumbago)
string(STRIP "${out}" flags)
check_run("pkg-config --variable=libdir" ${pkg} --variable=libdir plumbago)
string(STRIP "${out}" libdir)
check_run("pkg-config --variable=includedir" ${pkg} --variable=includedir plumbago)
string(STRIP "${out}" includedir)
if(NOT EXISTS ${libdir}/libplumbago.so OR NOT EXISTS ${includedir}/plumbago/plumbago.h)
  message(FATAL_ERROR "plumbago.pc does not point into the moved install: libdir ${libdir}, includedir ${includedir}")
endif()
separate_arguments(flags UNIX_COMMAND "${flags}")
check_run("compiling the consumer with the pkg-config flags"
          ${CC} ${SRC}/consumer/main.c ${flags} -Wl,-rpath,${libdir} -o ${T}/consumer_pc)
check_run("the pkg-config consumer" ${T}/consumer_pc)

# CMake: find_package(plumbago) from the moved prefix
check_run("configuring the CMake consumer" ${CMAKE_COMMAND} -S ${SRC}/consumer -B ${T}/consumer
          -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_C_COMPILER=${CC})
check_run("building the CMake consumer" ${CMAKE_COMMAND} --build ${T}/consumer)
check_run("the CMake consumer" ${T}/consumer/consumer)

foreach(f share/doc/plumbago/README.md share/doc/plumbago/docs/scenes.md share/plumbago/scenes/church.obj)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "${f} not installed")
  endif()
endforeach()

if(NOT CLI)
  return()
endif()
# The installed program: it finds its library ($ORIGIN rpath) and the bundled scenes (beside it
# in share/) wherever the install lies, from any working directory.
set(bin ${prefix}/bin/plumbago)
check_run("plumbago --version" ${bin} --version)
if(NOT out MATCHES "^plumbago [0-9]+\\.[0-9]+\\.[0-9]+")
  message(FATAL_ERROR "plumbago --version printed: ${out}")
endif()
execute_process(COMMAND ${bin} render ${prefix}/share/plumbago/scenes/church.json -o ${T}/church.png --size 96 --paper-mm 16.26 -q
                WORKING_DIRECTORY / RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the installed plumbago did not render the installed church (exit ${rc}):\n${err}")
endif()
file(SIZE ${T}/church.png size)
if(size LESS 1000)
  message(FATAL_ERROR "the installed plumbago wrote a ${size}-byte church.png")
endif()
# by name, into a folder that does not exist yet: the same drawing
execute_process(COMMAND ${bin} render church -o ${T}/by-name/church.png --size 96 --paper-mm 16.26 -q
                WORKING_DIRECTORY / RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "plumbago render church (a bundled scene by name) failed (exit ${rc}):\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${T}/church.png ${T}/by-name/church.png RESULT_VARIABLE diff)
if(NOT diff EQUAL 0)
  message(FATAL_ERROR "render church and render <share>/church.json differ")
endif()
# bench needs the scenes too: it finds the installed ones from /
execute_process(COMMAND ${bin} bench --quick --workloads church-2048 --modes exact --no-reference --no-scaling --no-figures
                WORKING_DIRECTORY / RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0 OR NOT out MATCHES "church-2048 +exact")
  message(FATAL_ERROR "the installed plumbago bench did not find the installed scenes (exit ${rc}):\n${out}\n${err}")
endif()
