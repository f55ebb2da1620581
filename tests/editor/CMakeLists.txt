# One QTest executable per tst_*.cpp file, label "editor".
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL editor SOURCES ${src}
                       LIBS marionette_editor GUI PCH editor)
  # Some tests start the real editor binary (screenshots, a crash for recovery).
  add_dependencies(${name} marionette)
endforeach()
