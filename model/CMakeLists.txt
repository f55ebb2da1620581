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
    LUPDATE_OPTIONS -no-obsolete -locations none)
endif()
