if(OPENFVP_WITH_VTK)
    openfvp_add_application(fvpToVTK SOURCES fvpToVTK.cpp LIBS openfvp_appcommon)
endif()
