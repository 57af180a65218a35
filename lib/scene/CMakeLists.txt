plb_layer(scene
  SOURCES mesh.cpp mesh_obj.cpp camera.cpp visibility.cpp spec.cpp methods.cpp fields.cpp analysis.cpp analysis_areas.cpp marks.cpp line_choice.cpp tone_chart.cpp render.cpp scene_json.cpp demo_models.cpp
    report.cpp render_request.cpp scan.cpp
  DEPS core model device strokes
  LIBS tinyobjloader::tinyobjloader)
