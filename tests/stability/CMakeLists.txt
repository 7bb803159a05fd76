# Stability at the extremes (issue 7 item 6; docs/stability.md): the quick cases of cases.txt,
# 0.15 s each at dl = 2 mm (4 mm for the spacing case). The long ones run from ./Allrun here.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/cases.txt stability_lines REGEX "^[^#].* quick ")
foreach(line IN LISTS stability_lines)
    string(REGEX MATCH "^[^ ]+" name "${line}")
    add_test(NAME stability.${name}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runStability.sh ${name} ${CMAKE_CURRENT_BINARY_DIR}/cases)
    set_tests_properties(stability.${name} PROPERTIES LABELS stability TIMEOUT 600
        ENVIRONMENT "OMP_NUM_THREADS=1;PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
endforeach()
