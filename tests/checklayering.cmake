# ctest layering: the layers' include rules (README "How it is built"), read from the sources:
# - kinematics/ includes neither Qt nor OpenMesh (Eigen and the standard library only);
# - model/ and cli/ include no Qt Widgets and no Qt3D;
# - Qt3D is included only under editor/viewport/ (so the renderer can be replaced);
# - no layer includes a layer above it (kinematics → model → cli / editor).
#   cmake -DSOURCE_DIR=<repository root> -P checklayering.cmake
set(problems)
function(check_files glob regex what)
  file(GLOB_RECURSE files ${SOURCE_DIR}/${glob})
  foreach(file ${files})
    file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include")
    foreach(line ${lines})
      if(line MATCHES "${regex}")
        file(RELATIVE_PATH relative ${SOURCE_DIR} ${file})
        set(problems "${problems}\n  ${relative}: ${line} (${what})")
      endif()
    endforeach()
  endforeach()
  set(problems "${problems}" PARENT_SCOPE)
endfunction()

check_files("kinematics/*" "[<\"](Q[A-Za-z0-9]*|Qt[A-Za-z0-9]*/[^>\"]*|OpenMesh/[^>\"]*)[>\"]"
            "kinematics knows only Eigen")
# Nothing reaches up a layer (the include root is the repository for every target, so only
# this check stops it).
check_files("kinematics/*" "[<\"](model|cli|editor)/" "kinematics is the bottom layer")
check_files("model/*" "[<\"](cli|editor)/" "model knows kinematics only")
check_files("cli/*" "[<\"]editor/" "the CLI knows model and kinematics only")
foreach(layer model cli)
  check_files("${layer}/*" "[<\"](Qt3D[A-Za-z]*/[^>\"]*|Q3D[A-Za-z]*|QtWidgets/[^>\"]*|QWidget|QApplication|QMainWindow|QDialog)[>\"]"
              "${layer} has no widgets and no Qt3D")
endforeach()
file(GLOB_RECURSE everything ${SOURCE_DIR}/editor/* ${SOURCE_DIR}/model/* ${SOURCE_DIR}/cli/*
     ${SOURCE_DIR}/kinematics/*)
foreach(file ${everything})
  if(file MATCHES "/editor/viewport/" OR NOT file MATCHES "\\.(h|cpp)$")
    continue()
  endif()
  file(STRINGS ${file} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"](Qt3D|Q3D)")
  foreach(line ${lines})
    file(RELATIVE_PATH relative ${SOURCE_DIR} ${file})
    set(problems "${problems}\n  ${relative}: ${line} (Qt3D only in editor/viewport/)")
  endforeach()
endforeach()
if(problems)
  message(FATAL_ERROR "layering broken:${problems}")
endif()
