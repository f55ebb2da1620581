# marionette (the editor), in three libraries so that the layering is what the build links:
#   marionette_editor_core  editor state, the posed mesh, the tools and the modelling controller
#                           they call (no widgets of their own, no Qt3D): what the views and
#                           the panels share
#   marionette_viewport     editor/viewport/: the 3D views, the only target that links Qt3D
#   marionette_editor       the application, its files and panels, on top of both
# plus a thin main, so the GUI tests drive the real MainWindow.
file(GLOB_RECURSE MARIONETTE_EDITOR_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
list(FILTER MARIONETTE_EDITOR_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")

set(MARIONETTE_EDITOR_CORE_SOURCES ${MARIONETTE_EDITOR_SOURCES})
list(FILTER MARIONETTE_EDITOR_CORE_SOURCES INCLUDE REGEX
     ".*/editor/(tools/.*|application/(editorstate|posedmesh|modellingcontroller)\\.(h|cpp))$")
set(MARIONETTE_VIEWPORT_SOURCES ${MARIONETTE_EDITOR_SOURCES})
list(FILTER MARIONETTE_VIEWPORT_SOURCES INCLUDE REGEX ".*/editor/viewport/.*")
list(REMOVE_ITEM MARIONETTE_EDITOR_SOURCES ${MARIONETTE_EDITOR_CORE_SOURCES}
     ${MARIONETTE_VIEWPORT_SOURCES})

add_library(marionette_editor_core STATIC ${MARIONETTE_EDITOR_CORE_SOURCES})
target_include_directories(marionette_editor_core PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(marionette_editor_core PUBLIC marionette_model Qt6::Gui
                      PRIVATE marionette_warnings)
marionette_use_pch(marionette_editor_core model)

add_library(marionette_viewport STATIC ${MARIONETTE_VIEWPORT_SOURCES})
target_link_libraries(marionette_viewport
  PUBLIC marionette_editor_core Qt6::Widgets Qt6::3DCore Qt6::3DRender Qt6::3DExtras
         Qt6::3DInput Qt6::3DLogic
  PRIVATE marionette_warnings)
marionette_use_pch(marionette_viewport editor)

add_library(marionette_editor STATIC ${MARIONETTE_EDITOR_SOURCES})
target_link_libraries(marionette_editor
  PUBLIC marionette_editor_core marionette_viewport marionette_resources Qt6::Widgets
         Qt6::Concurrent
  PRIVATE marionette_warnings)
target_compile_definitions(marionette_editor PRIVATE
  MARIONETTE_VERSION="${PROJECT_VERSION}")
marionette_use_pch(marionette_editor editor)

# Translations live in marionette_model (model/CMakeLists.txt), shared with marionette-cli.

add_executable(marionette main.cpp)
target_link_libraries(marionette PRIVATE marionette_editor marionette_warnings)

include(GNUInstallDirs)
install(TARGETS marionette RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
