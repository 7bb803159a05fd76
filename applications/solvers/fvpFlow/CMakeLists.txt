openfvp_add_application(fvpFlow SOURCES fvpFlow.cpp LIBS openfvp_appcommon)
