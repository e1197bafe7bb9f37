# io: files. The one atomic writer (QSaveFile), images through OpenImageIO (in a module loaded
# on first use, src/ImageCodec.h says why), meshes through OpenMesh, STEP and IGES through Open
# CASCADE.
include(GNUInstallDirs)
add_library(patchwork-image-codec MODULE src/ImageCodecOiio.cpp)
target_include_directories(patchwork-image-codec PRIVATE include ${PROJECT_SOURCE_DIR}/core/model/include)
target_link_libraries(patchwork-image-codec PRIVATE OpenImageIO::OpenImageIO patchwork_warnings)
set_target_properties(patchwork-image-codec PROPERTIES PREFIX "" AUTOMOC OFF
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/lib/patchwork)
install(TARGETS patchwork-image-codec LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/patchwork)
file(RELATIVE_PATH module_dir_from_bindir ${CMAKE_INSTALL_FULL_BINDIR}
     ${CMAKE_INSTALL_FULL_LIBDIR}/patchwork)

if(PATCHWORK_WITH_OPENCASCADE)
  set(cad_sources src/CadFaces.cpp src/CadFaceConversion.cpp src/FileReadWatch.cpp src/CadExport.cpp src/CadFaceBuilding.cpp src/CadImport.cpp
      src/CadMeshFallback.cpp src/CadSession.cpp src/CadTrimLoops.cpp)
  set(cad_libraries TKXDESTEP TKXDEIGES TKXCAF TKVCAF TKLCAF TKCAF TKSTEP TKIGES TKXSBase TKBRep
      TKTopAlgo TKGeomAlgo TKGeomBase TKG3d TKG2d TKMath TKernel TKShHealing TKMesh)
else()
  set(cad_sources src/CadUnavailable.cpp)
  set(cad_libraries)
endif()
patchwork_add_library(io
  SOURCES
    src/AtomicFile.cpp
    src/CadImportProcess.cpp
    src/FileKinds.cpp
    ${cad_sources}
    src/SceneFile.cpp
    src/ImageFile.cpp
    src/ObjReader.cpp
    src/ObjStatements.cpp
    src/ObjWriter.cpp
    src/MeshExport.cpp
  PUBLIC patchwork_tessellation Qt6::Core
  PRIVATE OpenMeshCore ${cad_libraries})
if(PATCHWORK_WITH_OPENCASCADE)
  target_include_directories(patchwork_io SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
endif()
set_target_properties(patchwork_io PROPERTIES AUTOMOC OFF)
# OpenMesh and Open CASCADE both name something Handle: never one unity batch.
set_source_files_properties(src/MeshExport.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_compile_definitions(patchwork_io PRIVATE
  PATCHWORK_MODULE_DIR_FROM_BINDIR="${module_dir_from_bindir}"
  PATCHWORK_IMAGE_CODEC_BUILD_PATH="$<TARGET_FILE:patchwork-image-codec>"
  # Known at generate time; the helper links this library, so it is not a dependency of it.
  PATCHWORK_IMPORT_BUILD_PATH="${PROJECT_BINARY_DIR}/app/patchwork-import")
add_dependencies(patchwork_io patchwork-image-codec)
