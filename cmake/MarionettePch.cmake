# Precompiled headers: a clean build on CI's two cores must stay well inside its time budget, and
# nearly every TU parses the same OpenMesh, Eigen and Qt headers. One PCH per flavour:
#   marionette_use_pch(<target> model|editor [TEST])
# Libraries compile their own. Tests of one flavour in one directory share a single PCH
# (REUSE_FROM the first test there that asks), which is valid because they are compiled with the
# same flags (Qt6::Test defines QT_TESTCASE_BUILDDIR per directory, so not across directories). Switch off with
# -DMARIONETTE_PCH=OFF (e.g. to check that every file includes what it uses).
option(MARIONETTE_PCH "Use precompiled headers" ON)

function(marionette_use_pch target flavour)
  if(NOT MARIONETTE_PCH)
    return()
  endif()
  cmake_parse_arguments(ARG "TEST" "" "" ${ARGN})
  set(header "${CMAKE_SOURCE_DIR}/cmake/pch/${flavour}_pch.h")
  if(NOT ARG_TEST)
    target_precompile_headers(${target} PRIVATE "${header}")
    return()
  endif()
  get_property(owner DIRECTORY PROPERTY MARIONETTE_PCH_TEST_OWNER_${flavour})
  if(owner)
    target_precompile_headers(${target} REUSE_FROM ${owner})
  else()
    target_precompile_headers(${target} PRIVATE "${header}" <QTest>)
    set_property(DIRECTORY PROPERTY MARIONETTE_PCH_TEST_OWNER_${flavour} ${target})
  endif()
endfunction()
