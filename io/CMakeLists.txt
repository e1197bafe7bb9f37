# io: files. The one atomic writer (QSaveFile), images through OpenImageIO, meshes through
# OpenMesh, STEP and IGES through Open CASCADE; the coming OBJ reader and writer.
patchwork_add_library(io
  SOURCES
    src/AtomicFile.cpp
    src/CadImport.cpp
    src/SceneFile.cpp
    src/ImageFile.cpp
    src/MeshExport.cpp
  PUBLIC patchwork_tessellation Qt6::Core
  PRIVATE OpenMeshCore OpenImageIO::OpenImageIO
          TKXDESTEP TKXDEIGES TKXCAF TKVCAF TKLCAF TKCAF TKSTEP TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo TKGeomBase TKG3d TKG2d TKMath
          TKernel TKShHealing)
target_include_directories(patchwork_io SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
set_target_properties(patchwork_io PROPERTIES AUTOMOC OFF)
