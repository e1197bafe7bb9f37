add_executable(core_tests placeholder.cpp)
