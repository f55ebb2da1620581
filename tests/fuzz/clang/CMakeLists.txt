# A separate small project, configured by ../CMakeLists.txt with clang++, so that the
# libFuzzer target does not depend on (or disturb) the main compiler's build. It compiles the
# MS3D codec sources directly with coverage and sanitizer instrumentation.
cmake_minimum_required(VERSION 3.25)
project(MarionetteFuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui)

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

# The glTF reader with what it builds documents from (mesh builder, rig, weights, project
# block) and tinygltf's implementation, all instrumented; OpenMesh and Qt are not.
find_package(OpenMesh REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
set(model ${MARIONETTE_SOURCE_DIR}/model)
set(kin ${MARIONETTE_SOURCE_DIR}/kinematics)
# The whole kinematics layer (Eigen only, small): limits call into swing-twist, IK helpers, ...
file(GLOB kin_sources CONFIGURE_DEPENDS ${kin}/*.cpp)
add_executable(fuzz_gltfreader
  ${MARIONETTE_SOURCE_DIR}/tests/fuzz/fuzz_gltfreader.cpp
  ${io}/gltfaccessors.cpp ${io}/gltfjson.cpp ${io}/gltfmeshlayout.cpp ${io}/gltfnodes.cpp
  ${io}/gltfprojectdata.cpp ${io}/gltfprojectimport.cpp ${io}/gltfreader.cpp
  ${io}/gltfsceneimport.cpp ${io}/gltfskeletonimport.cpp ${io}/gltftextures.cpp
  ${io}/gltfwriter.cpp ${io}/tinygltfimplementation.cpp ${io}/marionetteblock.cpp
  ${io}/ms3dweights.cpp
  ${model}/animation.cpp ${model}/documentfingerprint.cpp ${model}/meshbuilder.cpp
  ${model}/meshproperties.cpp ${model}/referenceimage.cpp ${model}/rig.cpp
  ${model}/skininfluences.cpp ${model}/skininfluencesquantise.cpp
  ${model}/hanim/hanimnames.cpp ${MARIONETTE_SOURCE_DIR}/resources/hanim/hanim.qrc
  ${kin_sources})
target_include_directories(fuzz_gltfreader PRIVATE ${MARIONETTE_SOURCE_DIR})
target_include_directories(fuzz_gltfreader SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_compile_definitions(fuzz_gltfreader PRIVATE _USE_MATH_DEFINES)
target_link_libraries(fuzz_gltfreader PRIVATE Qt6::Core Qt6::Gui OpenMeshCore Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
set_target_properties(fuzz_gltfreader PROPERTIES AUTOMOC OFF AUTORCC ON)
target_compile_options(fuzz_gltfreader PRIVATE -g -O1 ${sanitizers})
target_link_options(fuzz_gltfreader PRIVATE ${sanitizers})
