# A separate small project, configured by ../CMakeLists.txt with clang++, so that the
# libFuzzer target does not depend on (or disturb) the main compiler's build. It compiles the
# MS3D codec sources directly with coverage and sanitizer instrumentation.
cmake_minimum_required(VERSION 3.25)
project(MarionetteFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core)

if(NOT MARIONETTE_SOURCE_DIR)
  message(FATAL_ERROR "MARIONETTE_SOURCE_DIR must point at the repository root")
endif()
set(io ${MARIONETTE_SOURCE_DIR}/model/io)
add_executable(fuzz_ms3dreader
  ${MARIONETTE_SOURCE_DIR}/tests/fuzz/fuzz_ms3dreader.cpp
  ${io}/ms3dfile.cpp ${io}/ms3dhierarchy.cpp ${io}/ms3dreader.cpp ${io}/ms3dweights.cpp
  ${io}/ms3dwriter.cpp ${io}/ms3dlimits.cpp ${io}/ms3dsamplegenerator.cpp)
target_include_directories(fuzz_ms3dreader PRIVATE ${MARIONETTE_SOURCE_DIR})
target_link_libraries(fuzz_ms3dreader PRIVATE Qt6::Core)
# vptr checks need RTTI of every polymorphic type, including Qt's uninstrumented ones.
set(sanitizers -fsanitize=fuzzer,address,undefined -fno-sanitize=vptr
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
target_compile_options(fuzz_ms3dreader PRIVATE -g -O1 ${sanitizers})
target_link_options(fuzz_ms3dreader PRIVATE ${sanitizers})
