add_test(NAME install.findPackagePlugin
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testInstall.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.findPackagePlugin PROPERTIES LABELS install TIMEOUT 300)
