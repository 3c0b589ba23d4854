# QUADLAYOUT_REQUIRE_SHARED_DATA: the team's shared folder is part of the evidence, not an
# optional extra. With the option on, a missing folder (data/, reference/quadcheck.py) or a mesh
# that a README table of data/real, data/quadriflow or data/large lists but that is absent is a
# configure error, and the tests fail (instead of skipping) wherever the data is missing.
function(quadlayout_require_shared_data dir)
  foreach (required IN ITEMS "data/real/README.md" "data/quadriflow/README.md"
      "data/large/README.md" "reference/quadcheck.py")
    if (NOT EXISTS "${dir}/${required}")
      message(FATAL_ERROR "QUADLAYOUT_REQUIRE_SHARED_DATA is on but ${dir}/${required} is "
        "missing: set QUADLAYOUT_SHARED_DIR to the team's shared folder (or switch the option "
        "off to let the tests that need it skip)")
    endif ()
  endforeach ()
  foreach (folder IN ITEMS real quadriflow large)
    file(STRINGS "${dir}/data/${folder}/README.md" lines REGEX "^\\| *[^ |]+\\.obj *\\|")
    set(listed 0)
    set(missing "")
    foreach (line IN LISTS lines)
      string(REGEX REPLACE "^\\| *([^ |]+\\.obj) *\\|.*" "\\1" file "${line}")
      math(EXPR listed "${listed} + 1")
      if (NOT EXISTS "${dir}/data/${folder}/${file}")
        list(APPEND missing "${file}")
      endif ()
    endforeach ()
    if (listed EQUAL 0)
      message(FATAL_ERROR "${dir}/data/${folder}/README.md lists no mesh (no table row "
        "'| file.obj | ...' understood)")
    endif ()
    if (missing)
      string(REPLACE ";" ", " missing "${missing}")
      message(FATAL_ERROR "${dir}/data/${folder}/README.md lists meshes that are absent: "
        "${missing}")
    endif ()
    message(STATUS "Shared data: ${listed} meshes listed in data/${folder}/README.md, all present")
  endforeach ()
endfunction()
