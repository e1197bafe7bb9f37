# core: the B-spline model, evaluators, exact edits, scene, camera, lighting defaults, s3d
# text I/O, tessellation. GLM and the standard library only: no Qt, no file-format libraries.
patchwork_add_library(core
  SOURCES
    src/BSplineSurface.cpp
    src/BasisEvaluator.cpp
    src/BezierPatch.cpp
    src/Camera.cpp
    src/DeBoorEvaluator.cpp
    src/Error.cpp
    src/Evaluator.cpp
    src/Curvature.cpp
    src/Continuity.cpp
    src/HomogeneousCurve.cpp
    src/KnotVector.cpp
    src/Lighting.cpp
    src/NurbsCurve.cpp
    src/S3dLexer.cpp
    src/S3dFreeformBlocks.cpp
    src/S3dReader.cpp
    src/S3dWriter.cpp
    src/Scene.cpp
    src/SharedEdges.cpp
    src/SurfaceEdits.cpp
    src/Tessellator.cpp
    src/Trim.cpp
    src/TrimCrossings.cpp
    src/TrimShapes.cpp
  PUBLIC glm::glm)
target_compile_definitions(patchwork_core PUBLIC GLM_FORCE_XYZW_ONLY)
set_target_properties(patchwork_core PROPERTIES AUTOMOC OFF)
