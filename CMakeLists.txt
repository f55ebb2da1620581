cmake_minimum_required(VERSION 3.25)
project(Marionette VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Modelling and rigging editor for H-Anim humanoid virtual agents")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_AUTOMOC ON)
set(CMAKE_AUTORCC ON)

option(MARIONETTE_BUILD_EDITOR "Build the Qt3D editor (needs Qt3D and Widgets)" ON)
option(MARIONETTE_BUILD_TESTS "Build the QTest suites" ON)
option(MARIONETTE_BUILD_BENCH "Build marionette-bench (needs Google Benchmark)" ON)
option(MARIONETTE_BUILD_FUZZ "Build the libFuzzer target (needs clang)" ON)

# Test data that lives beside the clone (CI has it, a user's fresh clone usually does not).
set(MARIONETTE_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared" CACHE PATH
    "Folder holding testdata/ and data/hanim/ (tests skip when it is missing)")
get_filename_component(MARIONETTE_SHARED_DIR "${MARIONETTE_SHARED_DIR}" ABSOLUTE)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache caches precompiled-header builds only with these sloppiness settings.
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      ${CCACHE_PROGRAM})
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release)
endif()

set(MARIONETTE_QT_COMPONENTS Core Gui Concurrent Test LinguistTools)
if(MARIONETTE_BUILD_EDITOR)
  list(APPEND MARIONETTE_QT_COMPONENTS Widgets 3DCore 3DRender 3DExtras 3DInput 3DLogic)
endif()
find_package(Qt6 6.4 REQUIRED COMPONENTS ${MARIONETTE_QT_COMPONENTS})
find_package(OpenMesh REQUIRED)           # no version file: no version argument
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Warnings apply to our code only (added per target through this interface library).
add_library(marionette_warnings INTERFACE)
target_compile_options(marionette_warnings INTERFACE -Wall -Wextra -Wpedantic -Wno-deprecated-copy)

include(cmake/MarionettePch.cmake)
include(cmake/MarionetteTesting.cmake)
if(MARIONETTE_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(kinematics)
add_subdirectory(model)
add_subdirectory(cli)
if(MARIONETTE_BUILD_EDITOR)
  add_subdirectory(resources)
  add_subdirectory(editor)
endif()
if(MARIONETTE_BUILD_TESTS OR MARIONETTE_BUILD_BENCH OR MARIONETTE_BUILD_FUZZ)
  add_subdirectory(tests)
endif()
