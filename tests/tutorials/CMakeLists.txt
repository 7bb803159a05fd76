# Every tutorial shortened (label tutorials); the full runs are the tutorials' own Allrun.
add_test(NAME tutorial.dem.cylinderCollapse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/dem/cylinderCollapse
            LAYERS=6 ENSEMBLE=2 END_TIME=0.05
            collapse.png results.md layers6/VTK/layers6.pvd layers6/postProcessing/centroid/-1/centroid.dat
            layers6/ensemble/centroid.dat)
set_tests_properties(tutorial.dem.cylinderCollapse PROPERTIES LABELS tutorials TIMEOUT 600)
set_tests_properties(tutorial.dem.cylinderCollapse PROPERTIES
    ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
