# One QTest executable per tst_*.cpp file, label "model".
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  marionette_add_qtest(${name} LABEL model SOURCES ${src}
                       LIBS marionette_model PCH model)
endforeach()
