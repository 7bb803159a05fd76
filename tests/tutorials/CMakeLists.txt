# Every tutorial shortened (label tutorials); the full runs are the tutorials' own Allrun.
# Some also check the PNG frames of their render.py (fvpRender): the dependencies include what
# rendering needs, so a machine that cannot render fails them rather than skipping.
set(tutorial_path "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")

add_test(NAME tutorial.dem.cylinderCollapse
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/dem/cylinderCollapse
            LAYERS=6 ENSEMBLE=2 END_TIME=0.05
            collapse.png results.md layers6/VTK/layers6.pvd layers6/postProcessing/centroid/-1/centroid.dat
            layers6/ensemble/centroid.dat)
set_tests_properties(tutorial.dem.cylinderCollapse PROPERTIES LABELS tutorials TIMEOUT 600)
set_tests_properties(tutorial.dem.cylinderCollapse PROPERTIES ENVIRONMENT "${tutorial_path}")

# FVP tutorials: a few hundredths of a second each (< 60 s on 2 cores with OMP_NUM_THREADS=1).
add_test(NAME tutorial.fvp.hydrostaticTank
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvp/hydrostaticTank
            END_TIME=0.01
            results.md hydrostatic.png log.fvpFlow VTK/case.pvd render/case_pressure_0000.png
            postProcessing/bottom/0/pressureProbes.dat postProcessing/walls/0/wallForces.dat
            postProcessing/fluid/0/fluidStatistics.dat)
add_test(NAME tutorial.fvp.damBreak
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvp/damBreak
            CASES=mm2 RESOLUTIONS=20 END_TIME=0.03
            damBreak_mm2.png results.md mm2-20/log.fvpFlow mm2-20/VTK/mm2-20.pvd
            mm2-20/postProcessing/front/0/surgeFront.dat mm2-20/postProcessing/height/0/columnHeight.dat)
add_test(NAME tutorial.fvp.damBreakPlate
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvp/damBreakPlate
            END_TIME=0.01
            short/front.png short/log.fvpFlow short/VTK/short.pvd
            short/postProcessing/front/0/surgeFront.dat short/postProcessing/height/0/columnHeight.dat
            short/postProcessing/probes/0/pressureProbes.dat short/postProcessing/walls/0/wallForces.dat
            short/postProcessing/fluid/0/fluidStatistics.dat)
add_test(NAME tutorial.fvp.poiseuille
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvp/poiseuille
            RESOLUTIONS=20 END_TIME=0.03
            results.md poiseuille.png poiseuille-20/log.fvpFlow poiseuille-20/VTK/poiseuille-20.pvd
            poiseuille-20/postProcessing/profile/0/velocityProfile.dat
            poiseuille-20/postProcessing/fluid/0/fluidStatistics.dat)
set_tests_properties(tutorial.fvp.hydrostaticTank tutorial.fvp.damBreak tutorial.fvp.damBreakPlate
    tutorial.fvp.poiseuille
    PROPERTIES LABELS tutorials TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1;${tutorial_path}")

# Coupled (fvpDemFlow) tutorials, shortened: a few hundred steps at dl = 2 mm.
add_test(NAME tutorial.fvpDem.floatingCylinder
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvpDem/floatingCylinder
            DENSITIES=500 END_TIME=0.02
            results.md floatingCylinder.png rho500/log.fvpDemFlow rho500/VTK/rho500.pvd
            render/rho500_pressure_0000.png
            rho500/postProcessing/body/0/centroid.dat rho500/postProcessing/forces/0/bodyForces.dat
            rho500/postProcessing/level/0/surfaceElevation.dat)
add_test(NAME tutorial.fvpDem.damBreakCylinders
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh ${PROJECT_SOURCE_DIR}/tutorials/fvpDem/damBreakCylinders
            LAYERS=6 SPACING=2e-3 END_TIME=-0.99
            results.md centroid.png snapshots_layers6.png
            layers6-dem/log.fvpDemFlow layers6-nodem/log.fvpDemFlow layers6-dem/VTK/layers6-dem.pvd
            render/layers6-dem_body_0000.png render/layers6-nodem_body_0000.png
            layers6-dem/postProcessing/centroid/-1/centroid.dat
            layers6-dem/postProcessing/forces/-1/bodyForces.dat)
set_tests_properties(tutorial.fvpDem.floatingCylinder tutorial.fvpDem.damBreakCylinders
    PROPERTIES LABELS tutorials TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1;${tutorial_path}")
