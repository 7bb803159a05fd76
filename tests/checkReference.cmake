# Fails when docs/reference.md differs from `fvpInfo --markdown`.
execute_process(COMMAND ${FVPINFO} --markdown OUTPUT_VARIABLE generated RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fvpInfo --markdown failed (${rc})")
endif()
file(READ ${REFERENCE} stored)
if(NOT generated STREQUAL stored)
    message(FATAL_ERROR "docs/reference.md is out of date: regenerate it with\n"
                        "  build/bin/fvpInfo --markdown > docs/reference.md")
endif()
