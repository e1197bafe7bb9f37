# core: what every front end shares below the ray tracer and the widgets, as four libraries with
# an include root each (docs/architecture.md): model <- modeling, model <- tessellation <- io.
add_subdirectory(model)
if(PATCHWORK_FUZZ)
  return() # the fuzzing build needs only the model (the s3d reader)
endif()
add_subdirectory(modeling)
add_subdirectory(tessellation)
add_subdirectory(io)
