# The steps that the venv fixture scripts share (build_package.cmake, traffic_venv.cmake), included
# after setting FIXTURE (the ctest fixture's name, for the messages):
#   venv_require(<script> <var>...)   the -D variables the script needs (FATAL_ERROR naming a missing one);
#   run(<what> <command>...)          a step, timed; FATAL_ERROR with the command when it fails;
#   venv_with_requirements()          the venv VENV once (PYTHON -m venv), the pinned REQUIREMENTS into
#                                     it (pip cache PIP_CACHE); sets vpy, the venv's python.
macro(venv_require script)
  foreach(v ${ARGN})
    if(NOT DEFINED ${v})
      message(FATAL_ERROR "${script}: -D${v}=... is required")
    endif()
  endforeach()
endmacro()

function(run what)
  string(TIMESTAMP t0 "%s")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  string(TIMESTAMP t1 "%s")
  math(EXPR dt "${t1} - ${t0}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${FIXTURE}: ${what} failed (${rc}): ${ARGN}")
  endif()
  message(STATUS "${FIXTURE}: ${what}: ${dt} s")
endfunction()

macro(venv_with_requirements)
  set(vpy "${VENV}/bin/python")
  if(NOT EXISTS "${vpy}")
    run("venv ${VENV}" "${PYTHON}" -m venv "${VENV}")
  endif()
  run("requirements" "${vpy}" -m pip install --disable-pip-version-check --cache-dir "${PIP_CACHE}" -r "${REQUIREMENTS}")
endmacro()
