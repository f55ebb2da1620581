# One QTest executable per tst_*.cpp file, label "cli".
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL cli SOURCES ${src}
                       LIBS marionette_model)
endforeach()
