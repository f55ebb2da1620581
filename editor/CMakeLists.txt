# marionette (the editor): everything. Qt3D types only inside viewport/.
file(GLOB_RECURSE MARIONETTE_EDITOR_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
list(FILTER MARIONETTE_EDITOR_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")
if(MARIONETTE_EDITOR_SOURCES)
  # The editor is a library plus a thin main so the GUI tests drive the real MainWindow.
  add_library(marionette_editor STATIC ${MARIONETTE_EDITOR_SOURCES})
  target_include_directories(marionette_editor PUBLIC ${CMAKE_SOURCE_DIR})
  target_link_libraries(marionette_editor
    PUBLIC marionette_model marionette_resources Qt6::Widgets Qt6::Concurrent Qt6::3DCore
           Qt6::3DRender Qt6::3DExtras Qt6::3DInput
    PRIVATE marionette_warnings)
  target_compile_definitions(marionette_editor PRIVATE
    MARIONETTE_VERSION="${PROJECT_VERSION}")
  marionette_use_pch(marionette_editor editor)

  # Translations: English is the source language; marionette_<lang>.ts are compiled to .qm at
  # build time and embedded as :/i18n/marionette_<lang>.qm. The strings users see come from the
  # editor and from the model (undo command names, file errors), so lupdate reads both
  # (`cmake --build <dir> --target update_translations` refreshes the .ts files).
  file(GLOB MARIONETTE_TS_FILES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/translations/*.ts)
  file(GLOB_RECURSE MARIONETTE_MODEL_I18N_SOURCES CONFIGURE_DEPENDS
       ${CMAKE_SOURCE_DIR}/model/*.cpp ${CMAKE_SOURCE_DIR}/model/*.h)
  if(MARIONETTE_TS_FILES)
    qt_add_translations(marionette_editor
      TS_FILES ${MARIONETTE_TS_FILES}
      SOURCES ${MARIONETTE_EDITOR_SOURCES} main.cpp ${MARIONETTE_MODEL_I18N_SOURCES}
      RESOURCE_PREFIX /i18n
      LUPDATE_OPTIONS -no-obsolete -locations none)
  endif()

  add_executable(marionette main.cpp)
  target_link_libraries(marionette PRIVATE marionette_editor marionette_warnings)

  include(GNUInstallDirs)
  install(TARGETS marionette RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
