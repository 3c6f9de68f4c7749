find_package(GTest REQUIRED)
include(GoogleTest)

# One line per test program: hexsmooth_add_test(name source...)
# Tests are listed when ctest runs (PRE_TEST), so a file added under tests/malformed/ is picked up
# without a rebuild.
function(hexsmooth_add_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE hexsmooth_core GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    HEXSMOOTH_DATA_DIR="${HEXSMOOTH_DATA_DIR}"
    HEXSMOOTH_EXE="$<TARGET_FILE:hexsmooth>"
    HEXSMOOTH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  hexsmooth_set_flags(${name})
  add_dependencies(${name} hexsmooth)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST)
endfunction()

hexsmooth_add_test(test_quality quality/metric_test.cpp quality/summary_test.cpp
                   quality/hex_metrics_test.cpp)
hexsmooth_add_test(test_mesh mesh/adjacency_test.cpp)
hexsmooth_add_test(test_io io/vtk_reader_test.cpp io/writer_test.cpp io/netcdf_header_test.cpp
                   io/vtu_reader_test.cpp io/npy_reader_test.cpp)
hexsmooth_add_test(test_smooth smooth/smooth_test.cpp smooth/colouring_test.cpp
                   smooth/smooth_plan_test.cpp)
hexsmooth_add_test(test_cli cli/cli_test.cpp cli/devices_test.cpp cli/mesh_cli_test.cpp
                   cli/tessellate_test.cpp)
hexsmooth_add_test(test_malformed cli/malformed_inputs_test.cpp cli/signal_test.cpp)
hexsmooth_add_test(test_backend backend/opencl_test.cpp backend/sub_passes_test.cpp
                   backend/cl_errors_test.cpp backend/active_set_test.cpp
                   backend/backend_rule_test.cpp backend/js_bounds_test.cpp)
hexsmooth_add_test(test_geometry geometry/geometry_test.cpp)
hexsmooth_add_test(test_stl geometry/stl_reader_test.cpp geometry/triangle_geometry_test.cpp
                   geometry/triangle_surface_test.cpp geometry/triangle_opencl_test.cpp)
hexsmooth_add_test(test_generate generate/generate_test.cpp generate/stages_test.cpp generate/image_test.cpp
                   io/exodus_test.cpp io/pieces_test.cpp)
hexsmooth_add_test(test_geometry_smoothing smooth/geometry_smoothing_test.cpp)
hexsmooth_add_test(test_blocks io/blocks_test.cpp)

# Distributed runs under mpirun (label mpi), one ctest case per scenario of mpi/mpi_scenarios.sh:
# the same bits as the serial run at 1, 2, 3, 4 and 6 ranks, pieces, merge, failures.
if(MPI_CXX_FOUND)
  execute_process(COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_scenarios.sh --list
                  OUTPUT_VARIABLE HEXSMOOTH_MPI_SCENARIOS OUTPUT_STRIP_TRAILING_WHITESPACE)
  string(REPLACE "\n" ";" HEXSMOOTH_MPI_SCENARIOS "${HEXSMOOTH_MPI_SCENARIOS}")
  foreach(scenario ${HEXSMOOTH_MPI_SCENARIOS})
    add_test(NAME mpi.${scenario}
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi/mpi_scenarios.sh $<TARGET_FILE:hexsmooth>
                     ${HEXSMOOTH_DATA_DIR} ${scenario})
    set_tests_properties(mpi.${scenario} PROPERTIES LABELS mpi TIMEOUT 600 RUN_SERIAL TRUE)
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS mpi/mpi_scenarios.sh)
endif()
add_subdirectory(fuzz)
add_subdirectory(sweep)  # the fixed subset of the random-part sweep (label sweep)

# Every example, real mesh, method, backend and rank count gives the checksums recorded before
# the architecture work (tests/checksums/baseline.txt).
add_test(NAME checksums_equal_the_baseline
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/checksums/compare.sh $<TARGET_FILE:hexsmooth>)
set_tests_properties(checksums_equal_the_baseline PROPERTIES LABELS checksums TIMEOUT 900 RUN_SERIAL TRUE)
