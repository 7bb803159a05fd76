# fvpRender headless: a tank from particleGen + fvpToVTK rendered and the PNGs checked (seconds).
if(OPENFVP_WITH_VTK)
    add_test(NAME render.framesShowParticles
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testRender.sh ${PROJECT_SOURCE_DIR})
    set_tests_properties(render.framesShowParticles PROPERTIES LABELS render TIMEOUT 300
        ENVIRONMENT "PATH=${CMAKE_RUNTIME_OUTPUT_DIRECTORY}:$ENV{PATH}")
endif()
