# Compiler flags every hexsmooth target gets. -ffp-contract=off keeps the compiler from fusing a
# multiply and an add into an FMA: with it the host computes the same bits as the OpenCL kernels
# (built with FP_CONTRACT OFF), without it ~59% of scaled Jacobians differ in the last bit.
function(hexsmooth_set_flags target)
  target_compile_options(${target} PRIVATE -ffp-contract=off -fno-fast-math -Wall -Wextra
                         -Wno-unknown-pragmas)
endfunction()
