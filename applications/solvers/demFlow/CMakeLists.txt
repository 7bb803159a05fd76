openfvp_add_application(demFlow SOURCES demFlow.cpp LIBS openfvp_appcommon)
