# fvpRender headless: a tank from particleGen + fvpToVTK rendered and the PNGs checked (seconds).
if(OPENFVP_WITH_VTK)
    add_test(NAME render.framesShowParticles
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRender.sh ${PROJECT_SOURCE_DIR})
    set_tests_properties(render.framesShowParticles PROPERTIES LABELS render TIMEOUT 300
        ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
    # The same frames drawn by ParaView (pvbatch, paraview.simple; bin/fvpPvRender.py) with the
    # private copy of python3-paraview (etc/install-paraview-python): skipped only without
    # pvbatch or that copy. About 10 s on an idle machine (three pvbatch starts).
    add_test(NAME render.pvbatchFrame
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testPvbatch.sh ${PROJECT_SOURCE_DIR})
    set_tests_properties(render.pvbatchFrame PROPERTIES LABELS render TIMEOUT 120
        SKIP_RETURN_CODE 77
        ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
endif()
