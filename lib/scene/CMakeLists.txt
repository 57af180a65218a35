plb_layer(scene
  SOURCES mesh.cpp camera.cpp visibility.cpp render3d.cpp scene_json.cpp demo_models.cpp
    report.cpp render_request.cpp
  DEPS core model device strokes
  LIBS tinyobjloader::tinyobjloader)
