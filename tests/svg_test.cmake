# Strokes as SVG (issue 14): `render --svg` and `draw --svg` write SVG that a real XML parser
# reads, with one path per stroke the report counts, every point on the paper, sized in mm, and
# whose strokes, rasterised by rsvg-convert, cover the drawing (tests/svg_check.py says how).
# -DCLI=<plumbago> -DSRC=<source root> -DWORK=<scratch folder> -DPYTHON=<python3> -DRSVG=<rsvg-convert>
if(NOT RSVG OR NOT EXISTS "${RSVG}")
  message(FATAL_ERROR "rsvg-convert is missing: install librsvg2-bin (.ci/install-deps does)")
endif()
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${ARGN}: exit ${rc}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()

# the church in cells and in mm
run(${CLI} render ${SRC}/examples/scenes/church.json --size 200 --paper-mm 33.87 -q -o ${WORK}/church.png
    --svg ${WORK}/church.svg --report ${WORK}/church.json)
run(${PYTHON} ${SRC}/tests/svg_check.py ${WORK}/church.svg ${WORK}/church.json ${WORK}/church.png ${RSVG})
run(${CLI} render ${SRC}/examples/scenes/church.json --size 200 --paper-mm 33.87 -q -o ${WORK}/church_mm.png
    --svg ${WORK}/church_mm.svg --svg-units mm --report ${WORK}/church_mm.json)
run(${PYTHON} ${SRC}/tests/svg_check.py ${WORK}/church_mm.svg ${WORK}/church_mm.json ${WORK}/church_mm.png ${RSVG})
file(READ ${WORK}/church_mm.svg mm)
# 200 cells at 150 dpi are 33.867 mm, the viewBox's width and the width attribute alike
if(NOT mm MATCHES "width=\"33.867mm\"" OR NOT mm MATCHES "viewBox=\"0 0 33.867 ")
  message(FATAL_ERROR "the mm SVG is not 33.867 mm wide in both its size and its viewBox")
endif()
# a stroke file: three strokes (one a single dab) and a zigzag mark, one stroke, clipped once
file(WRITE ${WORK}/strokes.json [=[{"paper": {"width": 96, "height": 64},
 "items": [
  {"grade": "2B", "points": [[8, 8], [40, 30], [88, 12]], "character": {"pressure": [[0, 0.3], [0.5, 0.9], [1, 0.5]]}},
  {"grade": "HB", "tip": "broad", "points": [[10, 56], [86, 44]], "curve": "polyline", "character": {"pressure": 0.8}},
  {"grade": "4B", "points": [[60, 50]]},
  {"type": "zigzag", "grade": "2B", "path": [[20, 36], [70, 36]], "extent": 14, "d": 0.08,
   "clip": [[0, 0], [50, 0], [50, 64], [0, 64]]}
]}]=])
run(${CLI} draw ${WORK}/strokes.json -o ${WORK}/drawn.png --svg ${WORK}/drawn.svg)
run(${PYTHON} ${SRC}/tests/svg_check.py ${WORK}/drawn.svg 4 ${WORK}/drawn.png ${RSVG})
