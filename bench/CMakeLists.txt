# hexsmooth-bench-meshes: smooths every shared mesh and prints one JSON line per case.
add_executable(hexsmooth-bench-meshes smooth_meshes.cpp)
target_link_libraries(hexsmooth-bench-meshes PRIVATE hexsmooth_core)
target_compile_definitions(hexsmooth-bench-meshes PRIVATE HEXSMOOTH_DATA_DIR="${HEXSMOOTH_DATA_DIR}")
hexsmooth_set_flags(hexsmooth-bench-meshes)
set_target_properties(hexsmooth-bench-meshes PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# hexsmooth-bench: the kernel benchmark runner (Google Benchmark).
find_package(benchmark REQUIRED)
add_executable(hexsmooth-bench kernel_bench.cpp)
target_link_libraries(hexsmooth-bench PRIVATE hexsmooth_core benchmark::benchmark)
target_compile_definitions(hexsmooth-bench PRIVATE HEXSMOOTH_DATA_DIR="${HEXSMOOTH_DATA_DIR}")
hexsmooth_set_flags(hexsmooth-bench)
set_target_properties(hexsmooth-bench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# hexsmooth-bench-examples: generation + geometry-aware smoothing of the example geometries.
add_executable(hexsmooth-bench-examples mesh_examples.cpp)
target_link_libraries(hexsmooth-bench-examples PRIVATE hexsmooth_core)
target_compile_definitions(hexsmooth-bench-examples PRIVATE HEXSMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
hexsmooth_set_flags(hexsmooth-bench-examples)
set_target_properties(hexsmooth-bench-examples PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

# hexsmooth-bench-stl: reading and building a triangle surface (1M-triangle sphere by default).
add_executable(hexsmooth-bench-stl stl_bench.cpp)
target_link_libraries(hexsmooth-bench-stl PRIVATE hexsmooth_core)
target_include_directories(hexsmooth-bench-stl PRIVATE ${PROJECT_SOURCE_DIR}/tests)
hexsmooth_set_flags(hexsmooth-bench-stl)
set_target_properties(hexsmooth-bench-stl PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
