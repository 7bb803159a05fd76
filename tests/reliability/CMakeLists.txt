# Reliability of real solver runs (label reliability, in the default set; about a minute in all):
#   killRestart.*       kill -9 at random (seeded) moments, restart from latestTime, compare
#                       every time directory and the final state bitwise with an unbroken run
#   fluidRemoved        fluid leaving the domain is removed, counted, and survives a restart
#   numericalFailure.*  PPE that does not converge, fluid or a body leaving the domain (fluid:
#                       with leavingDomain.fluid stop, or more than maxFraction removed): exit 3,
#                       the message, the last good state in crash/<t>/, nothing overwritten
set(reliability_cases ${CMAKE_CURRENT_SOURCE_DIR}/cases)
set(reliability_bin $<TARGET_FILE_DIR:fvpRun>)

add_test(NAME reliability.killRestart.fvpDemFlow
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/killRestart.sh ${reliability_bin}
            ${reliability_cases}/sinkingCylinder 20 20261215)
add_test(NAME reliability.killRestart.demFlow
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/killRestart.sh ${reliability_bin}
            ${reliability_cases}/cylinderPile 10 7)
set_tests_properties(reliability.killRestart.fvpDemFlow reliability.killRestart.demFlow
    PROPERTIES LABELS reliability TIMEOUT 300)

add_test(NAME reliability.fluidRemoved
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/fluidRemoved.sh ${reliability_bin} ${reliability_cases})
set_tests_properties(reliability.fluidRemoved PROPERTIES LABELS reliability TIMEOUT 120)

foreach(scenario ppe fluidLeavesDomain fluidLost bodyLeavesDomain coupledPpe)
    add_test(NAME reliability.numericalFailure.${scenario}
        COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/numericalFailure.sh ${reliability_bin}
                ${reliability_cases} ${scenario})
    set_tests_properties(reliability.numericalFailure.${scenario}
        PROPERTIES LABELS reliability TIMEOUT 120)
endforeach()
