# marionette_kinematics: the math core. Eigen only; no Qt, no OpenMesh (enforced here).
file(GLOB MARIONETTE_KINEMATICS_SOURCES CONFIGURE_DEPENDS *.cpp *.h)
add_library(marionette_kinematics STATIC ${MARIONETTE_KINEMATICS_SOURCES})
target_include_directories(marionette_kinematics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
find_package(Threads REQUIRED)
target_link_libraries(marionette_kinematics PUBLIC Eigen3::Eigen Threads::Threads
                      PRIVATE marionette_warnings)
set_target_properties(marionette_kinematics PROPERTIES AUTOMOC OFF AUTORCC OFF AUTOUIC OFF
                      POSITION_INDEPENDENT_CODE ON)
