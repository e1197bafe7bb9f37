# patchwork_add_library(NAME SOURCES ... [PUBLIC deps...] [PRIVATE deps...])
# One library per concept: its public headers under NAME/include/patchwork/NAME/, its sources
# under NAME/src/. Only the include root is exported, so a library sees the headers of the
# libraries it links and no others: a lower library including a higher one fails to compile.
function(patchwork_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  # Headers are listed too, so AUTOMOC finds the Q_OBJECT classes in include/.
  file(GLOB headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/include/patchwork/${name}/*.h)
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
