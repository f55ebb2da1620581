# A separate small project, configured by ../CMakeLists.txt with clang++, so that the libFuzzer
# targets do not depend on (or disturb) the main compiler's build. It compiles what the readers
# need (kinematics, the model without Document and commands, the CLI's JSON readers) once, with
# coverage and sanitizer instrumentation, into one library the targets share.
cmake_minimum_required(VERSION 3.25)
project(MarionetteFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)
find_package(OpenMesh REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

if(NOT MARIONETTE_SOURCE_DIR)
  message(FATAL_ERROR "MARIONETTE_SOURCE_DIR must point at the repository root")
endif()
set(src ${MARIONETTE_SOURCE_DIR})

# vptr checks need RTTI of every polymorphic type, including Qt's uninstrumented ones.
set(sanitizers address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
    -fno-omit-frame-pointer)
file(GLOB fuzz_model_sources CONFIGURE_DEPENDS
     ${src}/kinematics/*.cpp ${src}/model/*.cpp ${src}/model/io/*.cpp)
# Document (a QObject with its undo stack) and what needs it are not readers.
list(FILTER fuzz_model_sources EXCLUDE REGEX ".*/model/document(edit|preview)?\\.cpp$")
list(FILTER fuzz_model_sources EXCLUDE REGEX ".*/model/undohistory\\.cpp$")
# The H-Anim layer (glTF import maps joint aliases, X3D export reads templates) with the
# resources it reads. Globbed like the rest so a new file there cannot break only this build.
file(GLOB fuzz_hanim_sources CONFIGURE_DEPENDS ${src}/model/hanim/*.cpp)
list(APPEND fuzz_model_sources ${fuzz_hanim_sources} ${src}/resources/hanim/hanim.qrc)
list(APPEND fuzz_model_sources ${src}/cli/jsonutil.cpp ${src}/cli/skeletonjson.cpp
     ${src}/cli/posejson.cpp ${src}/cli/dhjson.cpp)
add_library(fuzz_model STATIC ${fuzz_model_sources})
set_target_properties(fuzz_model PROPERTIES AUTORCC ON)
target_include_directories(fuzz_model PUBLIC ${src})
target_compile_definitions(fuzz_model PUBLIC _USE_MATH_DEFINES)
# glTF goes through tinygltf (header-only, its implementation in model/io) and nlohmann-json.
find_package(nlohmann_json 3 REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
target_include_directories(fuzz_model SYSTEM PUBLIC ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(fuzz_model PUBLIC Qt6::Core Qt6::Gui OpenMeshCore OpenMeshTools
                      Eigen3::Eigen nlohmann_json::nlohmann_json)
target_compile_options(fuzz_model PUBLIC -g -O1 -fsanitize=fuzzer-no-link,${sanitizers}
                       -Wno-deprecated-copy -Wno-deprecated-declarations)

function(marionette_fuzz_target name source)
  add_executable(${name} ${src}/tests/fuzz/${source})
  target_link_libraries(${name} PRIVATE fuzz_model)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,${sanitizers})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,${sanitizers})
  if(ARGN)
    target_compile_definitions(${name} PRIVATE ${ARGN})
  endif()
endfunction()

marionette_fuzz_target(fuzz_ms3dreader fuzz_ms3dreader.cpp)
marionette_fuzz_target(fuzz_ms3ddocument fuzz_ms3ddocument.cpp)
marionette_fuzz_target(fuzz_json fuzz_json.cpp)
marionette_fuzz_target(fuzz_marionetteblock fuzz_marionetteblock.cpp)
marionette_fuzz_target(fuzz_gltfreader fuzz_gltfreader.cpp)
# One reader target per format; PLY and STL twice, fed ASCII or binary seeds.
foreach(target obj:obj off:off ply_ascii:ply ply_binary:ply stl_ascii:stl stl_binary:stl om:om)
  string(REPLACE ":" ";" parts ${target})
  list(GET parts 0 name)
  list(GET parts 1 extension)
  marionette_fuzz_target(fuzz_${name} fuzz_meshreader.cpp FUZZ_EXTENSION="${extension}")
endforeach()
