# Every tutorial shortened (label tutorials); the full runs are the tutorials' own Allrun.
# Each tutorial has three tests:
#   tutorial.<name>          the shortened Allrun, fresh, with one thread (a fixture: its copy is
#                            kept in tests/tutorials/kept/<name> for the two below)
#   tutorial.<name>.restart  one of its runs again: half the steps, then restarted from
#                            latestTime; the final state must equal the fresh run's bitwise; for
#                            demFlow and fvpDemFlow the mid-run state must hold a DEM contact
#                            history (NO_CONTACT_HISTORY: must hold none, for a run that touches
#                            nothing)
#   tutorial.<name>.threads  the same run with 2 threads (every parallel loop threaded); the
#                            final state must equal the fresh run's bitwise
# runTutorial.sh describes the modes; each added test repeats a run of a few hundred steps.
# Some also check the PNG frames of their render.py (fvpRender): the dependencies include what
# rendering needs, so a machine that cannot render fails them rather than skipping.
set(tutorial_path "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
set(tutorial_runner ${CMAKE_CURRENT_SOURCE_DIR}/runTutorial.sh)
set(tutorial_kept ${CMAKE_CURRENT_BINARY_DIR}/kept)

# openfvp_tutorial(<name> <tutorialDir> <run> [NO_CONTACT_HISTORY] TIMEOUT <s>
#                  ARGS <VAR=value... check...>)
#   <run>: the case directory of the copy whose run the restart and thread tests repeat.
function(openfvp_tutorial name dir run)
    cmake_parse_arguments(T "NO_CONTACT_HISTORY" "TIMEOUT" "ARGS" ${ARGN})
    set(restart_options "")
    if(T_NO_CONTACT_HISTORY)
        set(restart_options --no-contact-history)
    endif()
    set(kept ${tutorial_kept}/${name})
    add_test(NAME tutorial.${name}
        COMMAND ${tutorial_runner} --keep ${kept} ${PROJECT_SOURCE_DIR}/tutorials/${dir} ${T_ARGS})
    add_test(NAME tutorial.${name}.restart
        COMMAND ${tutorial_runner} --restart ${kept} ${run} ${restart_options})
    add_test(NAME tutorial.${name}.threads COMMAND ${tutorial_runner} --threads ${kept} ${run})
    add_test(NAME tutorial.${name}.cleanup COMMAND ${CMAKE_COMMAND} -E rm -rf ${kept})
    set_tests_properties(tutorial.${name} PROPERTIES FIXTURES_SETUP tutorial.${name})
    set_tests_properties(tutorial.${name}.restart tutorial.${name}.threads
        PROPERTIES FIXTURES_REQUIRED tutorial.${name})
    set_tests_properties(tutorial.${name}.cleanup PROPERTIES FIXTURES_CLEANUP tutorial.${name})
    set_tests_properties(tutorial.${name} tutorial.${name}.restart tutorial.${name}.threads
        tutorial.${name}.cleanup
        PROPERTIES LABELS tutorials TIMEOUT ${T_TIMEOUT}
                   ENVIRONMENT "OMP_NUM_THREADS=1;${tutorial_path}")
endfunction()

openfvp_tutorial(dem.cylinderCollapse dem/cylinderCollapse layers6 TIMEOUT 600 ARGS
    LAYERS=6 ENSEMBLE=2 END_TIME=0.05
    collapse.png results.md layers6/VTK/layers6.pvd layers6/postProcessing/centroid/-1/centroid.dat
    layers6/ensemble/centroid.dat)

# FVP tutorials: a few hundredths of a second each (< 60 s on 2 cores with OMP_NUM_THREADS=1).
openfvp_tutorial(fvp.hydrostaticTank fvp/hydrostaticTank . TIMEOUT 300 ARGS
    END_TIME=0.01
    results.md hydrostatic.png log.fvpFlow VTK/case.pvd render/case_pressure_0000.png
    postProcessing/bottom/0/pressureProbes.dat postProcessing/walls/0/wallForces.dat
    postProcessing/fluid/0/fluidStatistics.dat)
openfvp_tutorial(fvp.damBreak fvp/damBreak mm2-20 TIMEOUT 300 ARGS
    CASES=mm2 RESOLUTIONS=20 END_TIME=0.03
    damBreak_mm2.png results.md mm2-20/log.fvpFlow mm2-20/VTK/mm2-20.pvd
    mm2-20/postProcessing/front/0/surgeFront.dat mm2-20/postProcessing/height/0/columnHeight.dat)
openfvp_tutorial(fvp.damBreakPlate fvp/damBreakPlate short TIMEOUT 300 ARGS
    END_TIME=0.01
    short/front.png short/log.fvpFlow short/VTK/short.pvd
    short/postProcessing/front/0/surgeFront.dat short/postProcessing/height/0/columnHeight.dat
    short/postProcessing/probes/0/pressureProbes.dat short/postProcessing/walls/0/wallForces.dat
    short/postProcessing/fluid/0/fluidStatistics.dat)
openfvp_tutorial(fvp.poiseuille fvp/poiseuille poiseuille-20 TIMEOUT 300 ARGS
    RESOLUTIONS=20 END_TIME=0.03
    results.md poiseuille.png poiseuille-20/log.fvpFlow poiseuille-20/VTK/poiseuille-20.pvd
    poiseuille-20/postProcessing/profile/0/velocityProfile.dat
    poiseuille-20/postProcessing/fluid/0/fluidStatistics.dat)
openfvp_tutorial(fvp.standingWave fvp/standingWave h24 TIMEOUT 300 ARGS
    RESOLUTIONS=24 END_TIME=0.02
    results.md standingWave.png h24/log.fvpFlow h24/VTK/h24.pvd)

# Coupled (fvpDemFlow) tutorials, shortened: a few hundred steps at dl = 2 mm.
# floatingCylinder: one body floating in the middle of the tank touches neither a wall nor
# another body, so its restart state has no contact history (damBreakCylinders' has).
openfvp_tutorial(fvpDem.floatingCylinder fvpDem/floatingCylinder rho500 NO_CONTACT_HISTORY
    TIMEOUT 300 ARGS
    DENSITIES=500 END_TIME=0.02
    results.md floatingCylinder.png rho500/log.fvpDemFlow rho500/VTK/rho500.pvd
    render/rho500_pressure_0000.png
    rho500/postProcessing/body/0/centroid.dat rho500/postProcessing/forces/0/bodyForces.dat
    rho500/postProcessing/level/0/surfaceElevation.dat)
openfvp_tutorial(fvpDem.damBreakCylinders fvpDem/damBreakCylinders layers6-dem TIMEOUT 300 ARGS
    LAYERS=6 SPACING=2e-3 END_TIME=-0.99
    results.md centroid.png snapshots_layers6.png
    layers6-dem/log.fvpDemFlow layers6-nodem/log.fvpDemFlow layers6-dem/VTK/layers6-dem.pvd
    render/layers6-dem_body_0000.png render/layers6-nodem_body_0000.png
    layers6-dem/postProcessing/centroid/-1/centroid.dat
    layers6-dem/postProcessing/forces/-1/bodyForces.dat)

# The plugin tutorial (docs/contactLawPlugin.md): its Allrun installs the build tree into the
# copy (./openfvp), builds the waltonBraun contact law against that installation with
# find_package(OpenFVP) and checks the law's restitution and contact time; the restart and
# 2-thread runs load the plugin so built. The discs touch from step 102 to about step 367:
# MIN_STEPS=600 repeats the whole run (600 steps, to its own endTime), so the 2-thread run
# covers the collision and the restart stops at step 300, inside it: the law's contact state
# (e_n) crosses the restart. (A repeat to an intermediate write time, 0.0003 with MIN_STEPS=300,
# is not bitwise: a run that ends there shortens its last steps differently from one that only
# writes there.) install.contactLawPlugin runs the same Allrun with only a fresh installation
# on PATH.
openfvp_tutorial(plugins.waltonBraunContact plugins/waltonBraunContact . TIMEOUT 300 ARGS
    results.md log.checkCase log.demFlow plugin/build/libwaltonBraun.so
    postProcessing/energy/0/kineticEnergy.dat postProcessing/overlap/0/overlapStats.dat)
set_tests_properties(tutorial.plugins.waltonBraunContact.restart
    tutorial.plugins.waltonBraunContact.threads PROPERTIES
    ENVIRONMENT "MIN_STEPS=600;OMP_NUM_THREADS=1;${tutorial_path}")
