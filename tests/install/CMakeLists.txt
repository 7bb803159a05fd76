add_test(NAME install.findPackagePlugin
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testInstall.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.findPackagePlugin PROPERTIES LABELS install TIMEOUT 300)

add_test(NAME install.contactLawPlugin
    COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/testContactLawPlugin.sh ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties(install.contactLawPlugin PROPERTIES LABELS install TIMEOUT 300)
