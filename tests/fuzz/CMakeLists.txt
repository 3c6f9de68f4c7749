# One fuzz target per reader. With HEXSMOOTH_FUZZ (clang) each links libFuzzer for campaigns
# (bench/fuzz.sh); otherwise each is a replay program, and ctest runs it over its seeds (the real
# files in the repository, the hand-made malformed inputs) and its corpus of every input that ever
# failed (tests/fuzz/corpus/TARGET/).
set(HEXSMOOTH_FUZZ_SEEDS_vtk ${PROJECT_SOURCE_DIR}/tests/data/mesquite
    ${PROJECT_SOURCE_DIR}/tests/malformed/vtk)
set(HEXSMOOTH_FUZZ_SEEDS_vtu ${PROJECT_SOURCE_DIR}/tests/data/meshio
    ${PROJECT_SOURCE_DIR}/tests/malformed/vtu)
set(HEXSMOOTH_FUZZ_SEEDS_exodus ${CMAKE_CURRENT_SOURCE_DIR}/seeds/exodus
    ${PROJECT_SOURCE_DIR}/tests/malformed/exodus)
set(HEXSMOOTH_FUZZ_SEEDS_spec ${PROJECT_SOURCE_DIR}/examples
    ${PROJECT_SOURCE_DIR}/tests/malformed/spec)
set(HEXSMOOTH_FUZZ_SEEDS_stl ${PROJECT_SOURCE_DIR}/tests/data/stl
    ${PROJECT_SOURCE_DIR}/tests/malformed/stl)
set(HEXSMOOTH_FUZZ_SEEDS_npy ${PROJECT_SOURCE_DIR}/tests/data/images
    ${PROJECT_SOURCE_DIR}/tests/malformed/npy)

# The mesh readers share one target source, the file extension picking the reader.
set(HEXSMOOTH_FUZZ_EXT_vtk .vtk)
set(HEXSMOOTH_FUZZ_EXT_vtu .vtu)
set(HEXSMOOTH_FUZZ_EXT_exodus .exo)

foreach(target vtk vtu exodus spec stl npy)
  set(exe fuzz_${target})
  if(target STREQUAL "spec" OR target STREQUAL "stl" OR target STREQUAL "npy")
    set(source fuzz_${target}.cpp)
  else()
    set(source fuzz_mesh_file.cpp)
  endif()
  if(HEXSMOOTH_FUZZ)
    add_executable(${exe} ${source})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${source} replay_main.cpp)
  endif()
  if(DEFINED HEXSMOOTH_FUZZ_EXT_${target})
    target_compile_definitions(${exe} PRIVATE HEXSMOOTH_FUZZ_EXT="${HEXSMOOTH_FUZZ_EXT_${target}}")
  endif()
  target_link_libraries(${exe} PRIVATE hexsmooth_core)
  target_include_directories(${exe} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  hexsmooth_set_flags(${exe})
  add_test(NAME fuzz_replay_${target}
           COMMAND ${exe} ${HEXSMOOTH_FUZZ_SEEDS_${target}} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
  set_tests_properties(fuzz_replay_${target} PROPERTIES LABELS fuzz TIMEOUT 300)
endforeach()
