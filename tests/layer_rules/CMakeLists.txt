# The layer rule is enforced at configure time; this test proves the check fires on a vo that links a driver.
add_test(NAME layer_rules.vo_linking_a_driver_fails_configure
         COMMAND ${CMAKE_COMMAND} -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/bad_vo
                 -DBINARY=${CMAKE_CURRENT_BINARY_DIR}/bad_vo -DMODULES=${PROJECT_SOURCE_DIR}/cmake
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_configure_failure.cmake)
