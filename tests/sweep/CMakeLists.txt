# A fixed subset of the random-part sweep (bench/sweep.sh, bench/sweep/FINDINGS.md), label sweep:
# each part at 12 and 20 cells must mesh with exit 0, no inverted hex and min Js >= 0.2.
# The parts are bench/sweep/random_parts.py --seed S --count 1 (part-S-0), copied here. On the code
# of 2026-12-14 only 6 of seeds 1..100 pass at both 12 and 20 cells (42, 72, 73, 82, 86, 96: all
# here) and 9 of seeds 101..200 (103, 107, 110, 139, 146, 158, 169, 173, 195: 146 and 169 here, the
# others are more ball-cut cubes and rotated blocks); every other seed of 1..200 fails at 12 or 20
# cells (FINDINGS.md lists those of 1..100, results/seeds-101-200.jsonl the rest).
# 4, 21 and 36 (handle on plate, cross-drilled blocks) pass since the untangling objective weighs
# corner volumes too (kernels/common/node_ops.h: HS_UNTANGLE_VOLUME); before it, at 12 cells, 21
# kept an inverted hex and 4 and 36 ended at 0.18.
set(HEXSMOOTH_SWEEP_PARTS 42 72 73 82 86 96 146 169 4 21 36)
foreach(seed ${HEXSMOOTH_SWEEP_PARTS})
  add_test(NAME sweep.part-${seed}-0
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_part.sh $<TARGET_FILE:hexsmooth>
                   ${CMAKE_CURRENT_SOURCE_DIR}/parts/part-${seed}-0.json 12 20)
  set_tests_properties(sweep.part-${seed}-0 PROPERTIES LABELS sweep TIMEOUT 120)
endforeach()
