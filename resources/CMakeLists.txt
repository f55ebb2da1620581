# Icons, the .desktop file and the translations, compiled into an object library so that the
# editor and its tests share them. (The editor calls Q_INIT_RESOURCE(resources) so the linker
# keeps the object even though the editor is a static library.)
add_library(marionette_resources OBJECT resources.qrc)
target_link_libraries(marionette_resources PUBLIC Qt6::Core)

include(GNUInstallDirs)
install(FILES marionette.desktop DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
install(FILES icons/marionette.svg DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps)
