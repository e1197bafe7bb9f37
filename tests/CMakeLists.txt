find_package(GTest CONFIG REQUIRED)
include(GoogleTest)

# Test-only helpers over the ray tracer (hole and acne counting by exhaustive search).
add_library(patchwork_testsupport STATIC support/HoleCount.cpp support/HoleCount.h
            support/ReferenceAudit.cpp support/ReferenceAudit.h support/TempDir.h)
target_include_directories(patchwork_testsupport PUBLIC support)
target_link_libraries(patchwork_testsupport PUBLIC patchwork_render PRIVATE patchwork_warnings)

add_subdirectory(core)
add_subdirectory(modeling)
add_subdirectory(tessellation)
add_subdirectory(io)
add_subdirectory(render)
if(PATCHWORK_BUILD_GUI)
  add_subdirectory(ui)
endif()
if(PATCHWORK_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG QUIET)
  if(benchmark_FOUND)
    add_subdirectory(bench)
  else()
    message(STATUS "Google Benchmark not found: tests/bench is not built")
  endif()
endif()
if(PATCHWORK_WITH_OPENCASCADE)
  set(cad_formats step-iges)
else()
  set(cad_formats none)
endif()
add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh
         $<TARGET_FILE:patchwork-cli> ${PROJECT_SOURCE_DIR}/scenes ${cad_formats})
add_test(NAME cli_farm_split COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/farm_split_test.sh
         $<TARGET_FILE:patchwork-cli> ${PROJECT_SOURCE_DIR}/scenes)

# Installing and packaging, as users do (not in sanitizer builds: nobody installs those).
if(PATCHWORK_BUILD_GUI AND NOT PATCHWORK_SANITIZE)
  add_test(NAME install COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install/install_test.sh
           ${PROJECT_BINARY_DIR} ${PROJECT_VERSION})
endif()
