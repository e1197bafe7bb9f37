# core: the B-spline model, evaluators, exact edits, scene, s3d I/O, tessellation. GLM only.
add_library(patchwork_core STATIC
  BSplineSurface.cpp
  BasisEvaluator.cpp
  Camera.cpp
  DeBoorEvaluator.cpp
  Evaluator.cpp
  KnotVector.cpp
  S3dReader.cpp
  S3dWriter.cpp
  Scene.cpp
  SurfaceEdits.cpp
  Tessellator.cpp
)
target_include_directories(patchwork_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(patchwork_core PUBLIC glm::glm PRIVATE patchwork_warnings)
target_compile_definitions(patchwork_core PUBLIC GLM_FORCE_XYZW_ONLY)
set_target_properties(patchwork_core PROPERTIES POSITION_INDEPENDENT_CODE ON AUTOMOC OFF)
