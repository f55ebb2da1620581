# One QTest executable per tst_*.cpp file, label "kinematics".
# tst_kdlcrosscheck checks FK against Orocos KDL (liborocos-kdl-dev). KDL's CMake config defines
# only variables (orocos_kdl_INCLUDE_DIRS, orocos_kdl_LIBRARIES = "orocos-kdl"), no target.
find_package(orocos_kdl QUIET)
file(GLOB tests CONFIGURE_DEPENDS tst_*.cpp)
foreach(src ${tests})
  get_filename_component(name ${src} NAME_WE)
  if(name STREQUAL "tst_kdlcrosscheck" AND NOT orocos_kdl_FOUND)
    message(STATUS "Orocos KDL not found: skipping ${name} (apt install liborocos-kdl-dev)")
    continue()
  endif()
  marionette_add_qtest(${name} LABEL kinematics SOURCES ${src}
                       LIBS marionette_kinematics)
  if(name STREQUAL "tst_kdlcrosscheck")
    target_include_directories(${name} SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
    target_link_libraries(${name} PRIVATE ${orocos_kdl_LIBRARIES})
  endif()
endforeach()
