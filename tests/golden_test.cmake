# Renders stay byte-identical across refactors: every output below is compared with the image
# stored in tests/golden/. They were made before the library was reorganised into layers (issue
# 15) and held through it; the new reading of the deposit (issue 10) stored them again. A change
# that means to alter drawings stores them again with -DUPDATE=ON and says so. Issue 21 stored
# swatch.png once more, for its labels: they are drawn by OpenImageIO's text rendering in DejaVu
# Sans instead of a 5x7 bitmap font, on a sheet of 24-cell swatches (16 before: too narrow for
# legible labels); every other image stayed byte-identical. The same
# issue made chart --step count from 1, so the church's mass-shading chart is --step 2. Issue 22
# gave the paper a physical size and stored the renders again: the paper's default dpi became 127
# (a grain of 0.2 mm) and --size the output's pixels, so each render names a paper (--paper-mm)
# of as many cells as its output has pixels (160 px: 32 mm, 160 cells). church.json sets its own
# 150 dpi (27.1 mm for 160 cells): its renders, the chart, the swatch, the strokes and the image
# renders stayed byte-identical; the scenes at the default dpi were stored again.
# Issue 22 made `plumbago image` draw (edge lines, hatching) by default: image.png keeps the
# one-cell method with --method cells, and image_drawn.png (new) is the default. The same issue
# then stored every image again for the pencil's character: outlines with a sharpened point and
# the shading leaving their cells, mass pressed by a wandering hand, a heavier paper (weight
# 0.1) and a toothier semi-rough texture (the swatch, strokes and image renders change with the
# paper). Issue 22 stored them all once more when the semi-rough and rough tooth was gathered
# into clusters, the paper's weight became 0.03 and outlines are gone over twice. Its reflected
# light (light.reflected) changes none of them (no stored scene has a smooth region);
# image_drawn.png was stored again when the drawn method's strokes left their lattice (each up
# to a third of the spacing off it).
# Issue 23 made the shading's spacings lengths on the paper (cells of 127 dpi, scaled by the
# paper's dpi): the renders at the default dpi stayed byte-identical; church.json's 150 dpi
# renders and its chart were stored again (mean unchanged at 0.851, mean difference 0.005).
# Issue 22 gave cube_mass.json's paper the hold (1.5, docs/model.md step 9): cube_mass.png was
# stored again; every other image stayed byte-identical (their papers keep hold 0).
# -DCLI=<plumbago> -DSRC=<source root> -DWORK=<scratch folder> [-DUPDATE=ON to store new images]
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
set(G ${SRC}/tests/golden)
set(S ${SRC}/examples/scenes)
set(failures "")

function(golden name)
  execute_process(COMMAND ${CLI} ${ARGN} -o ${WORK}/${name}.png RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plumbago ${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  if(UPDATE)
    file(COPY_FILE ${WORK}/${name}.png ${G}/${name}.png)
    return()
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/${name}.png ${G}/${name}.png
                  RESULT_VARIABLE diff)
  if(NOT diff EQUAL 0)
    set(failures "${failures} ${name}" PARENT_SCOPE)
  endif()
endfunction()

foreach(scene cube_mass cube_hatching cube_feathering parallelepipeds church desk chair)
  set(mm 32)  # 160 cells at 127 dpi; church.json's paper is 150 dpi: 27.1 mm
  if(scene STREQUAL "church")
    set(mm 27.1)
  endif()
  golden(${scene} render ${S}/${scene}.json --size 160 --paper-mm ${mm} --quiet)
endforeach()
golden(church_reference render ${S}/church.json --size 128 --paper-mm 21.68 --device reference --quiet)
golden(church_seed7 render ${S}/church.obj --size 128 --paper-mm 25.6 --seed 7 --quiet)
golden(chart_church chart ${S}/church.json --step 2)
golden(swatch swatch --size 24 --quiet)
golden(strokes draw ${G}/strokes.json)
golden(strokes_reference draw ${G}/strokes.json --device reference)
golden(sphere testimage sphere --size 96)
execute_process(COMMAND ${CLI} testimage sphere --size 96 -o ${WORK}/input.png RESULT_VARIABLE rc)
golden(image image ${WORK}/input.png --method cells --quiet)
golden(image_drawn image ${WORK}/input.png --quiet)

if(failures)
  message(FATAL_ERROR "renders differ from the stored images:${failures} (outputs in ${WORK})")
endif()
