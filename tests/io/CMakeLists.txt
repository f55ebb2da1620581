# One QTest executable per tst_*.cpp file, label "model".
# Assimp (libassimp-dev) is an independent MS3D/OBJ/PLY reader the tests cross-check with when it
# is installed. The define is set for the whole directory (not per test) so all tests here share
# one precompiled header (cmake/MarionettePch.cmake).
find_package(assimp CONFIG QUIET)
if(TARGET assimp::assimp)
  add_compile_definitions(MARIONETTE_HAVE_ASSIMP)
else()
  add_compile_definitions(MARIONETTE_NO_ASSIMP)
  message(STATUS "Assimp not found: the MS3D/OBJ/PLY tests run without the Assimp cross-check")
endif()

file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL model SOURCES ${src}
                       LIBS marionette_model PCH model)
endforeach()

# tst_openmeshformat checks its exports with Assimp; tst_ms3dassimp checks the MS3D writer with
# it (and skips itself without it).
if(TARGET assimp::assimp)
  foreach(name tst_openmeshformat tst_ms3dassimp tst_gltfinterop tst_bvhexport)
    if(TARGET ${name})
      target_link_libraries(${name} PRIVATE assimp::assimp)
    endif()
  endforeach()
endif()
