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

  # Translations live in marionette_model (model/CMakeLists.txt), shared with marionette-cli.

  add_executable(marionette main.cpp)
  target_link_libraries(marionette PRIVATE marionette_editor marionette_warnings)

  include(GNUInstallDirs)
  install(TARGETS marionette RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
