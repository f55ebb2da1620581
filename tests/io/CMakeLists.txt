# One QTest executable per tst_*.cpp file, label "model".
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL model SOURCES ${src}
                       LIBS marionette_model)
endforeach()

# tst_openmeshformat cross-checks its exports with Assimp when it is installed (libassimp-dev).
find_package(assimp QUIET)
if(TARGET tst_openmeshformat AND TARGET assimp::assimp)
  target_link_libraries(tst_openmeshformat PRIVATE assimp::assimp)
  target_compile_definitions(tst_openmeshformat PRIVATE MARIONETTE_HAVE_ASSIMP)
elseif(TARGET tst_openmeshformat)
  message(STATUS "Assimp not found: tst_openmeshformat runs without the Assimp cross-check")
endif()

# tst_ms3dassimp cross-checks the MS3D writer with Assimp (Debian libassimp-dev: target
# assimp::assimp). Without Assimp the test still builds and skips itself.
if(TARGET tst_ms3dassimp)
  find_package(assimp CONFIG QUIET)
  if(TARGET assimp::assimp)
    target_link_libraries(tst_ms3dassimp PRIVATE assimp::assimp)
  else()
    target_compile_definitions(tst_ms3dassimp PRIVATE MARIONETTE_NO_ASSIMP)
  endif()
endif()
