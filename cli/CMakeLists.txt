# marionette-cli: batch work and scripting over model + kinematics (QCoreApplication, no GUI).
file(GLOB MARIONETTE_CLI_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
if(MARIONETTE_CLI_SOURCES)
  add_executable(marionette-cli ${MARIONETTE_CLI_SOURCES})
  target_link_libraries(marionette-cli PRIVATE marionette_model marionette_warnings)
endif()
