# libFuzzer targets for every reader (tests/fuzz/fuzz_*.cpp), built by clang++ in a separate
# small project (clang/) so that a g++ build is not affected. Skipped when no clang++ is found,
# and in sanitizer builds (the asan preset) which would only build them a second time.
#   run all for a while: tools/dev.sh fuzz [SECONDS]
#   run one: build/<dir>/tests/fuzz/clang/fuzz_obj NEW_DIR tests/fuzz/corpus/obj
# Seed corpora: tests/fuzz/corpus/<target>/ (small generated files).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(MARIONETTE_FUZZ_CXX "${CMAKE_CXX_COMPILER}")
else()
  find_program(MARIONETTE_FUZZ_CXX NAMES clang++ clang++-16 clang++-15 clang++-14)
endif()

if(NOT MARIONETTE_FUZZ_CXX)
  message(STATUS "clang++ not found: the fuzz targets are not built")
  return()
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "Sanitizer build: the fuzz targets are built by the non-sanitizer builds only")
  return()
endif()

set(MARIONETTE_FUZZ_TARGETS
    ms3dreader ms3ddocument obj off ply_ascii ply_binary stl_ascii stl_binary om json
    marionetteblock gltfreader
    CACHE INTERNAL "libFuzzer targets (fuzz_<name>), each with tests/fuzz/corpus/<name>/")

include(ExternalProject)
set(fuzz_binary_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
ExternalProject_Add(fuzz_targets
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/clang
  BINARY_DIR ${fuzz_binary_dir}
  CMAKE_ARGS
    -DCMAKE_CXX_COMPILER=${MARIONETTE_FUZZ_CXX}
    -DCMAKE_BUILD_TYPE=RelWithDebInfo
    -DCMAKE_CXX_COMPILER_LAUNCHER=${CCACHE_PROGRAM}
    -DCMAKE_PREFIX_PATH=${CMAKE_PREFIX_PATH}
    -DQt6_DIR=${Qt6_DIR}
    -DMARIONETTE_SOURCE_DIR=${CMAKE_SOURCE_DIR}
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON         # the inner build is incremental; this picks up source changes
  USES_TERMINAL_BUILD ON)

# A short bounded run of each target as a test (label "fuzz"), about 8 s each so that all of them
# stay under two minutes: libFuzzer writes new inputs into a fresh directory per target, and
# reads the seeds (tests/fuzz/corpus/<name>, and the real MS3D samples when ../shared is there;
# only read; -max_len keeps the big ones quick). A crash, a leak or a violated invariant fails.
if(MARIONETTE_BUILD_TESTS)
  foreach(name ${MARIONETTE_FUZZ_TARGETS})
    set(work ${CMAKE_CURRENT_BINARY_DIR}/work/${name})
    file(MAKE_DIRECTORY ${work})
    set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    if(name MATCHES "^ms3d" AND EXISTS "${MARIONETTE_SHARED_DIR}/testdata/ms3d")
      list(APPEND seeds "${MARIONETTE_SHARED_DIR}/testdata/ms3d")
    endif()
    add_test(NAME fuzz_${name}_smoke
             COMMAND ${fuzz_binary_dir}/fuzz_${name} -seed=1 -max_total_time=8 -runs=2000000
                     -max_len=65536 -rss_limit_mb=2048 -timeout=20 -print_final_stats=1
                     ${work} ${seeds})
    set_tests_properties(fuzz_${name}_smoke PROPERTIES LABELS fuzz TIMEOUT 300
                         ENVIRONMENT "MARIONETTE_FUZZ_SEED_DIR=${work}")
  endforeach()
endif()
