cmake_minimum_required(VERSION 3.21)
project(hexsmooth VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(HexsmoothFlags)

option(HEXSMOOTH_BUILD_TESTS "Build the test suite" ON)
option(HEXSMOOTH_BUILD_BENCH "Build the benchmarks" ON)
set(HEXSMOOTH_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/data" CACHE PATH
    "Folder of the real meshes used by tests and benchmarks (tests/data, with their notices)")

find_package(CLI11 REQUIRED)
find_package(OpenCL REQUIRED)
find_package(nlohmann_json REQUIRED)
# Debian's libexodusii-dev ships no CMake config: Exodus 6.02 links as -lexoIIv2c -lnetcdf.
find_path(EXODUS_INCLUDE_DIR exodusII.h REQUIRED)
find_library(EXODUS_LIBRARY exoIIv2c REQUIRED)
find_library(NETCDF_LIBRARY netcdf REQUIRED)
find_library(METIS_LIBRARY metis REQUIRED)
find_package(pugixml REQUIRED)
find_package(ZLIB REQUIRED)
find_package(MPI COMPONENTS CXX)

# Kernel sources, includes inlined, embedded as one string (cmake/EmbedKernels.cmake).
set(HEXSMOOTH_KERNELS laplace.cl optimize.cl quality.cl triad.cl)
file(GLOB HEXSMOOTH_KERNEL_DEPS ${CMAKE_CURRENT_SOURCE_DIR}/kernels/*.cl
     ${CMAKE_CURRENT_SOURCE_DIR}/kernels/common/*.h)
string(REPLACE ";" "," HEXSMOOTH_KERNEL_LIST "${HEXSMOOTH_KERNELS}")
set(HEXSMOOTH_KERNEL_CPP ${CMAKE_BINARY_DIR}/generated/kernel_source.cpp)
add_custom_command(
  OUTPUT ${HEXSMOOTH_KERNEL_CPP}
  COMMAND ${CMAKE_COMMAND} -DKERNEL_DIR=${CMAKE_CURRENT_SOURCE_DIR}/kernels
          -DOUTPUT=${HEXSMOOTH_KERNEL_CPP} -DSOURCES=${HEXSMOOTH_KERNEL_LIST}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedKernels.cmake
  DEPENDS ${HEXSMOOTH_KERNEL_DEPS} ${CMAKE_CURRENT_SOURCE_DIR}/cmake/EmbedKernels.cmake
  COMMENT "Embedding OpenCL kernels" VERBATIM)

add_library(hexsmooth_core STATIC
  host/util/input_file.cpp
  host/util/temp_files.cpp
  host/util/worker_pool.cpp
  host/mesh/hex_mesh.cpp
  host/mesh/checksum.cpp
  host/mesh/structured_grid.cpp
  host/quality/quality.cpp
  host/quality/metrics_file.cpp
  host/io/vtk_legacy_reader.cpp
  host/io/mesh_io.cpp
  host/io/exodus_io.cpp
  host/io/netcdf_header.cpp
  host/io/isolated_read.cpp
  host/io/vtk_arrays.cpp
  host/io/vtu_reader.cpp
  host/io/mesh_pieces.cpp
  host/io/stl_reader.cpp
  host/io/npy_reader.cpp
  host/geometry/geometry.cpp
  host/geometry/triangle_surface.cpp
  host/geometry/stl_geometry.cpp
  host/geometry/tessellate.cpp
  host/geometry/triangle_topology.cpp
  host/geometry/triangle_features.cpp
  host/geometry/triangle_bvh.cpp
  host/geometry/triangle_winding.cpp
  host/generate/overlay_grid.cpp
  host/generate/hex_generator.cpp
  host/generate/manifold_repair.cpp
  host/generate/grid_hexes.cpp
  host/generate/pillow_layer.cpp
  host/generate/classification.cpp
  host/generate/boundary_decisions.cpp
  host/generate/projection.cpp
  host/generate/numbering.cpp
  host/generate/boundary_sets.cpp
  host/parallel/communicator.cpp
  host/parallel/ghost_exchange.cpp
  host/parallel/local_part.cpp
  host/parallel/rank_piece.cpp
  host/parallel/rank_steps.cpp
  host/parallel/rank_generation.cpp
  host/smooth/smooth_options.cpp
  host/smooth/colouring.cpp
  host/backend/reference_backend.cpp
  host/backend/sub_passes.cpp
  host/smooth/smoother.cpp
  host/smooth/constraint_release.cpp
  host/backend/backend_select.cpp
  host/backend/opencl/devices.cpp
  host/backend/opencl/opencl_backend.cpp
  host/backend/opencl/cl_errors.cpp
  host/backend/opencl/kernels.cpp
  ${HEXSMOOTH_KERNEL_CPP})
target_include_directories(hexsmooth_core PUBLIC host kernels)
find_package(Threads REQUIRED)
target_link_libraries(hexsmooth_core PUBLIC Threads::Threads)
target_include_directories(hexsmooth_core PRIVATE ${EXODUS_INCLUDE_DIR})
target_link_libraries(hexsmooth_core PUBLIC OpenCL::OpenCL nlohmann_json::nlohmann_json
                      ${EXODUS_LIBRARY} ${NETCDF_LIBRARY} ${METIS_LIBRARY} pugixml::pugixml ZLIB::ZLIB)
hexsmooth_set_flags(hexsmooth_core)

add_executable(hexsmooth host/cli/main.cpp host/cli/commands.cpp host/cli/smooth_on_ranks.cpp
               host/cli/smooth_command.cpp host/cli/mesh_command.cpp host/cli/merge_command.cpp
               host/cli/progress.cpp)
target_link_libraries(hexsmooth PRIVATE hexsmooth_core CLI11::CLI11)
if(MPI_CXX_FOUND)
  target_sources(hexsmooth PRIVATE host/parallel/mpi_comm.cpp)
  target_link_libraries(hexsmooth PRIVATE MPI::MPI_CXX)
  target_compile_definitions(hexsmooth PRIVATE HEXSMOOTH_HAVE_MPI)
endif()
hexsmooth_set_flags(hexsmooth)
set_target_properties(hexsmooth PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

if(HEXSMOOTH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(HEXSMOOTH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
