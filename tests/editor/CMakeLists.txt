# One QTest executable per tst_*.cpp file, label "editor".
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL editor SOURCES ${src}
                       LIBS marionette_editor GUI PCH editor)
  # Some tests start the real editor binary (screenshots, a crash for recovery).
  add_dependencies(${name} marionette)
endforeach()

# The Spanish translation holds every string of the code (lupdate on a copy, see the script).
if(TARGET Qt6::lupdate)
  add_test(NAME translations_current
           COMMAND ${CMAKE_COMMAND} -DLUPDATE=$<TARGET_FILE:Qt6::lupdate>
                   -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/translations_current
                   -P ${CMAKE_SOURCE_DIR}/tests/i18n/checktranslations.cmake)
  set_tests_properties(translations_current PROPERTIES LABELS editor TIMEOUT 120)
endif()
