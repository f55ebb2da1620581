# marionette_model: the document. Qt Core + Gui (QUndoStack, QImage), OpenMesh, kinematics.
# No widgets, no Qt3D (enforced by what is linked here).
file(GLOB_RECURSE MARIONETTE_MODEL_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(marionette_model STATIC ${MARIONETTE_MODEL_SOURCES}
            ${CMAKE_SOURCE_DIR}/resources/hanim/hanim.qrc)
target_include_directories(marionette_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(marionette_model
  PUBLIC marionette_kinematics Qt6::Core Qt6::Gui OpenMeshCore OpenMeshTools
  PRIVATE marionette_warnings)
# OpenMesh's headers need _USE_MATH_DEFINES on some platforms and warn on -Wpedantic.
target_compile_definitions(marionette_model PUBLIC _USE_MATH_DEFINES)
set_target_properties(marionette_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
marionette_use_pch(marionette_model model)

# glTF 2.0 through Debian's libtinygltf-dev. Its library code is compiled here, in
# io/tinygltfimplementation.cpp only (TINYGLTF_IMPLEMENTATION), so that sanitizer and fuzz builds
# instrument it too; it needs nlohmann-json3-dev. io/tinygltf.h sets the options every user shares.
find_path(TINYGLTF_INCLUDE_DIR tiny_gltf.h REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
target_include_directories(marionette_model SYSTEM PRIVATE ${TINYGLTF_INCLUDE_DIR})
target_link_libraries(marionette_model PRIVATE nlohmann_json::nlohmann_json)
# Third-party code: its warnings are not ours to fix, and it is compiled without the PCH.
set_source_files_properties(io/tinygltfimplementation.cpp PROPERTIES COMPILE_OPTIONS "-w"
                            SKIP_PRECOMPILE_HEADERS ON)

# Translations: English is the source language; translations/marionette_<lang>.ts are compiled
# to .qm at build time and embedded here as :/i18n/marionette_<lang>.qm, so the editor and
# marionette-cli (both link this library) load the same files. lupdate reads every layer that
# shows text to users (`cmake --build <dir> --target update_translations` refreshes the .ts
# files; the test translations_current fails while one is behind the code).
file(GLOB MARIONETTE_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
file(GLOB_RECURSE MARIONETTE_I18N_SOURCES CONFIGURE_DEPENDS
     ${CMAKE_SOURCE_DIR}/model/*.cpp ${CMAKE_SOURCE_DIR}/model/*.h
     ${CMAKE_SOURCE_DIR}/cli/*.cpp ${CMAKE_SOURCE_DIR}/cli/*.h
     ${CMAKE_SOURCE_DIR}/editor/*.cpp ${CMAKE_SOURCE_DIR}/editor/*.h)
if(MARIONETTE_TS_FILES)
  qt_add_translations(marionette_model
    TS_FILES ${MARIONETTE_TS_FILES}
    SOURCES ${MARIONETTE_I18N_SOURCES}
    RESOURCE_PREFIX /i18n
    # -I: sources include each other from the repository root ("editor/tools/...").
    LUPDATE_OPTIONS -no-obsolete -locations none -I ${CMAKE_SOURCE_DIR})
endif()
