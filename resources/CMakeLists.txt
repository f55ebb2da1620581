# Icons, the .desktop file and the translations, compiled into an object library so that the
# editor and its tests share them.
add_library(marionette_resources OBJECT resources.qrc)
target_link_libraries(marionette_resources PUBLIC Qt6::Core)
