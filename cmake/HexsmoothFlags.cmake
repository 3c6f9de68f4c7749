# Compiler flags every hexsmooth target gets. -ffp-contract=off keeps the compiler from fusing a
# multiply and an add into an FMA: with it the host computes the same bits as the OpenCL kernels
# (built with FP_CONTRACT OFF), without it ~59% of scaled Jacobians differ in the last bit.
# -fno-math-errno lets sqrt be one instruction, also in vector lanes (no errno is ever read after
# math calls; IEEE square roots and quotients are correctly rounded in either form, same bits).
#
# HEXSMOOTH_SANITIZE builds everything with AddressSanitizer and UBSan (any finding aborts);
# HEXSMOOTH_FUZZ (clang) adds libFuzzer's coverage instrumentation for the fuzz targets.
option(HEXSMOOTH_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXSMOOTH_FUZZ "Build the fuzz targets with libFuzzer (clang; implies the sanitizers)" OFF)
set(HEXSMOOTH_SANITIZER_FLAGS)
if(HEXSMOOTH_SANITIZE OR HEXSMOOTH_FUZZ)
  list(APPEND HEXSMOOTH_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize-recover=all
       -fno-omit-frame-pointer)
endif()
if(HEXSMOOTH_FUZZ)
  list(APPEND HEXSMOOTH_SANITIZER_FLAGS -fsanitize=fuzzer-no-link)
endif()

function(hexsmooth_set_flags target)
  target_compile_options(${target} PRIVATE -ffp-contract=off -fno-fast-math -fno-math-errno -Wall -Wextra
                         -Wno-unknown-pragmas ${HEXSMOOTH_SANITIZER_FLAGS})
  target_link_options(${target} PRIVATE ${HEXSMOOTH_SANITIZER_FLAGS})
endfunction()
