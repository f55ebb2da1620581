# One QTest executable per tst_*.cpp file, label "cli". The tests run the built marionette-cli
# (MARIONETTE_BINARY_DIR/cli/marionette-cli) with QProcess, so it is built first; they also link
# marionette_cli_core to test the JSON readers directly.
# The Assimp define is set for the whole directory so the tests share one precompiled header.
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  add_compile_definitions(MARIONETTE_HAVE_ASSIMP)
endif()

file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL cli SOURCES ${src}
                       LIBS marionette_cli_core PCH model)
  add_dependencies(${name} marionette-cli)
endforeach()

# tst_cli_convert and tst_cli_info check MS3D files with Assimp, an independent reader, when it
# is installed (libassimp-dev); without it they check Marionette's side only.
if(TARGET assimp::assimp)
  foreach(name tst_cli_convert tst_cli_info)
    if(TARGET ${name})
      target_link_libraries(${name} PRIVATE assimp::assimp)
    endif()
  endforeach()
endif()
