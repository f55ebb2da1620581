# marionette_add_qtest(<name> LABEL <label> SOURCES <files...> LIBS <targets...> [GUI] [TIMEOUT <s>]
#                     [PCH model|editor])
#
# One QTest executable per unit, registered with CTest under <label>. GUI tests run under
# `xvfb-run -a` with the OpenGL Qt3D renderer (RHI captures come back upside down) when Xvfb is
# there; everything else runs with the offscreen platform so no display is needed.
function(marionette_add_qtest name)
  cmake_parse_arguments(ARG "GUI" "LABEL;TIMEOUT;PCH" "SOURCES;LIBS" ${ARGN})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE Qt6::Test marionette_warnings ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE
    MARIONETTE_SHARED_DIR="${MARIONETTE_SHARED_DIR}"
    MARIONETTE_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
    MARIONETTE_BINARY_DIR="${CMAKE_BINARY_DIR}")
  if(ARG_PCH)
    marionette_use_pch(${name} ${ARG_PCH} TEST)
    # Every test includes its own moc ("tst_x.moc"), so AUTOMOC's mocs_compilation.cpp is empty;
    # with the precompiled header it still took about 2 s per test (3 minutes of a clean build).
    set_source_files_properties(
      "${CMAKE_CURRENT_BINARY_DIR}/${name}_autogen/mocs_compilation.cpp"
      TARGET_DIRECTORY ${name} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
  endif()
  set(env "XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
  if(ARG_GUI)
    find_program(XVFB_RUN xvfb-run)
    if(XVFB_RUN)
      add_test(NAME ${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1600x1000x24" $<TARGET_FILE:${name}>)
      list(APPEND env "QT3D_RENDERER=opengl" "QT_QPA_PLATFORM=xcb" "LIBGL_ALWAYS_SOFTWARE=1")
    else()
      add_test(NAME ${name} COMMAND $<TARGET_FILE:${name}>)
      list(APPEND env "QT3D_RENDERER=opengl")
    endif()
  else()
    add_test(NAME ${name} COMMAND $<TARGET_FILE:${name}>)
    list(APPEND env "QT_QPA_PLATFORM=offscreen")
  endif()
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABEL}" TIMEOUT ${ARG_TIMEOUT}
                       ENVIRONMENT "${env}")
endfunction()

# Qt warns when XDG_RUNTIME_DIR is missing or not private; give the tests one of their own.
file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/xdg-runtime")
file(CHMOD "${CMAKE_BINARY_DIR}/xdg-runtime" DIRECTORY_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE)
