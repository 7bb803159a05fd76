openfvp_add_application(fvpInfo SOURCES fvpInfo.cpp LIBS openfvp_appcommon)
