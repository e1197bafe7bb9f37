# io: files. The one atomic writer (QSaveFile), images through OpenImageIO, meshes through
# OpenMesh; the coming STEP/IGES/OBJ readers and writers. Uses core and Qt Core only.
patchwork_add_library(io
  SOURCES
    src/AtomicFile.cpp
    src/ImageFile.cpp
    src/MeshExport.cpp
  PUBLIC patchwork_tessellation Qt6::Core
  PRIVATE OpenMeshCore OpenImageIO::OpenImageIO)
set_target_properties(patchwork_io PROPERTIES AUTOMOC OFF)
