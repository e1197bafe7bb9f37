cmake_minimum_required(VERSION 3.25)
project(Patchwork VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "B-spline surface modeller and exact ray tracer")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PATCHWORK_BUILD_TESTS "Build the test suite" ON)
option(PATCHWORK_BUILD_BENCHMARKS "Build the benchmarks in tests/bench (when Google Benchmark is found)" ON)
option(PATCHWORK_BUILD_GUI "Build the Qt editor (ui/ and the patchwork app)" ON)
option(PATCHWORK_FUZZ "Build only core and the fuzzers (needs clang)" OFF)

# Warnings apply to our targets only; third-party headers come in as SYSTEM.
add_library(patchwork_warnings INTERFACE)
target_compile_options(patchwork_warnings INTERFACE -Wall -Wextra -Wpedantic)
if(CMAKE_UNITY_BUILD)
  # CI's sanitizer builds compile in unity batches (scripts/test.sh): there a .cpp's
  # anonymous-namespace types meet other files' classes, which GCC warns of as if from a header.
  target_compile_options(patchwork_warnings INTERFACE -Wno-subobject-linkage)
endif()

# Sanitizer builds (scripts/test.sh): address+undefined, or thread.
set(PATCHWORK_SANITIZE "" CACHE STRING "Sanitizers for every target: address,undefined or thread")
if(PATCHWORK_SANITIZE)
  add_compile_options(-fsanitize=${PATCHWORK_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PATCHWORK_SANITIZE})
endif()

include(cmake/PatchworkLibrary.cmake)
find_package(glm CONFIG REQUIRED)

# The fuzzing build needs only the core and the fuzzer (clang, no Qt or render libraries).
if(PATCHWORK_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  find_package(OpenCASCADE CONFIG QUIET) # the STEP and IGES import's fuzzer, if it is there
  add_subdirectory(core)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(embree 3 CONFIG REQUIRED)
find_package(hwy CONFIG REQUIRED) # Google Highway: SIMD with run-time dispatch
find_package(OpenImageIO CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)
# STEP and IGES (io). Optional: without it those formats answer "built without Open CASCADE".
option(PATCHWORK_WITH_OPENCASCADE "Read and write STEP and IGES through Open CASCADE" ON)
if(PATCHWORK_WITH_OPENCASCADE)
  find_package(OpenCASCADE CONFIG REQUIRED)
endif()
# Debian's OpenImageIO target lists /usr/include/opencv4, absent without OpenCV: drop it.
foreach(prop INTERFACE_INCLUDE_DIRECTORIES INTERFACE_SYSTEM_INCLUDE_DIRECTORIES)
  get_target_property(dirs OpenImageIO::OpenImageIO ${prop})
  if(dirs)
    list(FILTER dirs EXCLUDE REGEX "opencv4")
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES ${prop} "${dirs}")
  endif()
endforeach()

set(qt_components Core Gui)
if(PATCHWORK_BUILD_GUI)
  list(APPEND qt_components Widgets OpenGL OpenGLWidgets Concurrent)
endif()
if(PATCHWORK_BUILD_TESTS)
  list(APPEND qt_components Test)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${qt_components})
qt_standard_project_setup()

# The card's shape: core (model, modeling, tessellation, io) <- render <- ui (document, widgets)
# <- app (every front end). docs/architecture.md draws the libraries inside each.
add_subdirectory(core)
add_subdirectory(render)
if(PATCHWORK_BUILD_GUI)
  add_subdirectory(ui)
endif()
add_subdirectory(app)

if(PATCHWORK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/Install.cmake)
