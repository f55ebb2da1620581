# ctest ci_requirements: in CI (CI=true) every cross-check and every real-data test must run, so
# a missing ../shared, Assimp or Orocos KDL fails here instead of turning tests into skips (or
# into tests that were never built). Outside CI it only reports what is missing.
#   cmake -DSHARED_DIR=... -DHAVE_ASSIMP=ON|OFF -DHAVE_KDL=ON|OFF -P checkrequirements.cmake
set(missing)
if(NOT EXISTS "${SHARED_DIR}/testdata/ms3d" OR NOT EXISTS "${SHARED_DIR}/data/hanim")
  list(APPEND missing "the shared test data (${SHARED_DIR}/testdata/ms3d, data/hanim)")
endif()
if(NOT HAVE_ASSIMP)
  list(APPEND missing "Assimp (libassimp-dev)")
endif()
if(NOT HAVE_KDL)
  list(APPEND missing "Orocos KDL (liborocos-kdl-dev)")
endif()
if(missing)
  list(JOIN missing ", " text)
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "CI=true but missing: ${text}; the tests that need them would skip")
  endif()
  message(STATUS "missing (tests that need them skip): ${text}")
endif()
