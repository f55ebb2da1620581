# marionette-cli: batch work and scripting over model + kinematics (QCoreApplication, no GUI).
# Every subcommand is its own file (fkcommand.cpp, dhcommand.cpp, ...) registered in main.cpp;
# the JSON readers (skeletonjson, posejson, dhjson) and output helpers live in
# marionette_cli_core so later subcommands and the CLI tests reuse them.
file(GLOB MARIONETTE_CLI_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
list(FILTER MARIONETTE_CLI_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
add_library(marionette_cli_core STATIC ${MARIONETTE_CLI_SOURCES})
target_include_directories(marionette_cli_core PUBLIC ${CMAKE_SOURCE_DIR})
# The model-file subcommands (info, convert, rig, pose, fk --skeleton FILE.ms3d) need the model.
target_link_libraries(marionette_cli_core PUBLIC marionette_kinematics marionette_model Qt6::Core
                      PRIVATE marionette_warnings)
set_target_properties(marionette_cli_core PROPERTIES AUTOMOC OFF)

add_executable(marionette-cli main.cpp)
target_link_libraries(marionette-cli PRIVATE marionette_cli_core marionette_model
                      marionette_warnings)
target_compile_definitions(marionette-cli PRIVATE MARIONETTE_VERSION="${PROJECT_VERSION}")

include(GNUInstallDirs)
install(TARGETS marionette-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
