# ctest translations_current: fails when translations/marionette_es.ts is behind the code — a
# user-visible string lupdate finds in model/, cli/ or editor/ that the .ts does not hold
# translated.
# Runs lupdate on a copy, so the source tree is never touched. To fix: run
#   cmake --build <build dir> --target update_translations
# and translate what it marks unfinished.
#   cmake -DLUPDATE=... -DSOURCE_DIR=... -DWORK_DIR=... -P checktranslations.cmake
file(MAKE_DIRECTORY "${WORK_DIR}")
file(GLOB ts_files "${SOURCE_DIR}/translations/*.ts")
if(NOT ts_files)
  message(FATAL_ERROR "no translations/*.ts in ${SOURCE_DIR}")
endif()
foreach(ts ${ts_files})
  get_filename_component(name "${ts}" NAME)
  set(copy "${WORK_DIR}/${name}")
  file(COPY_FILE "${ts}" "${copy}")
  execute_process(
    COMMAND "${LUPDATE}" -silent -I "${SOURCE_DIR}" -extensions cpp,h "${SOURCE_DIR}/model"
            "${SOURCE_DIR}/cli"
            "${SOURCE_DIR}/editor"
            -ts "${copy}" -no-obsolete -locations none
    RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "lupdate failed (${rc}) on ${name}")
  endif()
  file(READ "${ts}" before)
  file(READ "${copy}" after)
  string(REGEX MATCHALL "<message" before_messages "${before}")
  string(REGEX MATCHALL "<message" after_messages "${after}")
  string(REGEX MATCHALL "type=\"unfinished\"" unfinished "${after}")
  list(LENGTH before_messages n_before)
  list(LENGTH after_messages n_after)
  list(LENGTH unfinished n_unfinished)
  if(NOT n_before EQUAL n_after OR n_unfinished GREATER 0)
    message(FATAL_ERROR "${name} is not current: the code has ${n_after} strings, the file "
                        "${n_before}, ${n_unfinished} untranslated. Run the update_translations "
                        "target and translate them.")
  endif()
  message(STATUS "${name}: ${n_after} strings, all translated")
endforeach()
