# libFuzzer targets for the MS3D and glTF readers (tests/fuzz/fuzz_*.cpp), built by clang++ in a
# separate small project (clang/) so that a g++ build is not affected. Skipped when no clang++
# is found, and in sanitizer builds (the asan preset) which would only build it a second time.
#   run: build/<dir>/tests/fuzz/clang/fuzz_ms3dreader -max_len=65536 NEW_DIR ../shared/testdata/ms3d
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  set(MARIONETTE_FUZZ_CXX "${CMAKE_CXX_COMPILER}")
else()
  find_program(MARIONETTE_FUZZ_CXX NAMES clang++ clang++-16 clang++-15 clang++-14)
endif()

if(NOT MARIONETTE_FUZZ_CXX)
  message(STATUS "clang++ not found: the MS3D fuzz target is not built")
  return()
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  message(STATUS "Sanitizer build: the MS3D fuzz target is built by the non-sanitizer builds only")
  return()
endif()

include(ExternalProject)
set(fuzz_binary_dir ${CMAKE_CURRENT_BINARY_DIR}/clang)
ExternalProject_Add(fuzz_ms3dreader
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

# A short deterministic run as a test (label "fuzz"): a fresh corpus directory first (libFuzzer
# writes new inputs there; the target seeds it with generated models), then the samples when
# ../shared is there (only read; -max_len keeps the big ones quick).
if(MARIONETTE_BUILD_TESTS)
  set(fuzz_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus)
  file(MAKE_DIRECTORY ${fuzz_corpus})
  set(fuzz_seeds)
  if(EXISTS "${MARIONETTE_SHARED_DIR}/testdata/ms3d")
    set(fuzz_seeds "${MARIONETTE_SHARED_DIR}/testdata/ms3d")
  endif()
  add_test(NAME fuzz_ms3dreader_smoke
           COMMAND ${fuzz_binary_dir}/fuzz_ms3dreader -seed=1 -runs=20000 -max_len=65536
                   -rss_limit_mb=2048 ${fuzz_corpus} ${fuzz_seeds})
  set_tests_properties(fuzz_ms3dreader_smoke PROPERTIES LABELS fuzz TIMEOUT 300
                       ENVIRONMENT "MARIONETTE_FUZZ_SEED_DIR=${fuzz_corpus}")
  # The glTF reader: new inputs go to a fresh folder, the committed seeds are only read.
  set(gltf_corpus ${CMAKE_CURRENT_BINARY_DIR}/corpus-gltf)
  file(MAKE_DIRECTORY ${gltf_corpus})
  add_test(NAME fuzz_gltfreader_smoke
           COMMAND ${fuzz_binary_dir}/fuzz_gltfreader -seed=1 -runs=10000 -max_len=65536
                   -rss_limit_mb=2048 ${gltf_corpus} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/gltf)
  set_tests_properties(fuzz_gltfreader_smoke PROPERTIES LABELS fuzz TIMEOUT 300)
endif()
