if(MARIONETTE_BUILD_TESTS)
  # What CI must have (tests/checkrequirements.cmake) and the layers' include rules
  # (tests/checklayering.cmake), as tests of their own.
  find_package(assimp CONFIG QUIET)
  find_package(orocos_kdl QUIET)
  set(have_assimp OFF)
  if(TARGET assimp::assimp)
    set(have_assimp ON)
  endif()
  set(have_kdl OFF)
  if(orocos_kdl_FOUND)
    set(have_kdl ON)
  endif()
  add_test(NAME ci_requirements
           COMMAND ${CMAKE_COMMAND} -DSHARED_DIR=${MARIONETTE_SHARED_DIR}
                   -DHAVE_ASSIMP=${have_assimp} -DHAVE_KDL=${have_kdl}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/checkrequirements.cmake)
  set_tests_properties(ci_requirements PROPERTIES LABELS meta)
  add_test(NAME layering
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/checklayering.cmake)
  set_tests_properties(layering PROPERTIES LABELS meta)
  add_subdirectory(kinematics)
  add_subdirectory(model)
  add_subdirectory(io)
  add_subdirectory(cli)
  if(MARIONETTE_BUILD_EDITOR)
    add_subdirectory(editor)
  endif()
endif()
if(MARIONETTE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MARIONETTE_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
