# patchwork_add_library(NAME SOURCES ... [HEADERS_IN DIR] [PUBLIC deps...] [PRIVATE deps...])
# One library per concept: its public headers under include/patchwork/DIR/ (DIR is NAME unless
# HEADERS_IN says otherwise: the rooms of render keep patchwork/render/ as their include path),
# its sources under src/. Only the include root is exported, so a library sees the headers of
# the libraries it links and no others: a lower library including a higher one fails to compile.
function(patchwork_add_library name)
  cmake_parse_arguments(ARG "" "HEADERS_IN" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  if(NOT ARG_HEADERS_IN)
    set(ARG_HEADERS_IN ${name})
  endif()
  # Headers are listed too, so AUTOMOC finds the Q_OBJECT classes in include/ (rooms included).
  file(GLOB_RECURSE headers CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/include/patchwork/${ARG_HEADERS_IN}/*.h)
  add_library(patchwork_${name} STATIC ${ARG_SOURCES} ${headers})
  target_include_directories(patchwork_${name}
    PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_link_libraries(patchwork_${name} PUBLIC ${ARG_PUBLIC} PRIVATE ${ARG_PRIVATE} patchwork_warnings)
  # No fused multiply-adds behind our back: the SIMD kernels repeat the scalar arithmetic
  # operation for operation, so a ray gets the same bits whichever path traces it.
  target_compile_options(patchwork_${name} PRIVATE -ffp-contract=off)
  set_target_properties(patchwork_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
