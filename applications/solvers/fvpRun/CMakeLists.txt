openfvp_add_application(fvpRun SOURCES fvpRun.cpp LIBS openfvp_appcommon)
