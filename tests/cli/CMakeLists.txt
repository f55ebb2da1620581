# One QTest executable per tst_*.cpp file, label "cli". The tests run the built marionette-cli
# (MARIONETTE_BINARY_DIR/cli/marionette-cli) with QProcess, so it is built first; they also link
# marionette_cli_core to test the JSON readers directly.
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL cli SOURCES ${src}
                       LIBS marionette_cli_core)
  add_dependencies(${name} marionette-cli)
endforeach()

# tst_cli_convert and tst_cli_info check MS3D files with Assimp, an independent reader, when it
# is installed (libassimp-dev); without it they check Marionette's side only.
find_package(assimp CONFIG QUIET)
foreach(name tst_cli_convert tst_cli_info)
  if(TARGET ${name} AND TARGET assimp::assimp)
    target_link_libraries(${name} PRIVATE assimp::assimp)
    target_compile_definitions(${name} PRIVATE MARIONETTE_HAVE_ASSIMP)
  endif()
endforeach()
