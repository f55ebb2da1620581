# marionette_model: the document. Qt Core + Gui (QUndoStack, QImage), OpenMesh, kinematics.
# No widgets, no Qt3D (enforced by what is linked here).
file(GLOB_RECURSE MARIONETTE_MODEL_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(marionette_model STATIC ${MARIONETTE_MODEL_SOURCES}
            ${CMAKE_SOURCE_DIR}/resources/hanim/hanim.qrc)
target_include_directories(marionette_model PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(marionette_model
  PUBLIC marionette_kinematics Qt6::Core Qt6::Gui Qt6::Concurrent OpenMeshCore OpenMeshTools
  PRIVATE marionette_warnings)
# OpenMesh's headers need _USE_MATH_DEFINES on some platforms and warn on -Wpedantic.
target_compile_definitions(marionette_model PUBLIC _USE_MATH_DEFINES)
set_target_properties(marionette_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
marionette_use_pch(marionette_model model)
