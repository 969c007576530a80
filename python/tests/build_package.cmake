# ctest fixture python_package (python/tests.cmake): the Python package built from this source tree
# into a venv of the build directory.
#   cmake -DPYTHON=python3 -DVENV=<dir> -DSOURCE_DIR=<repo> -DBUILD_DIR=<dir> -DPIP_CACHE=<dir>
#         -DREQUIREMENTS=<file> -P build_package.cmake
# 1. the venv, once (python3 -m venv: Debian's python3-venv, or a pyenv/python.org interpreter);
# 2. the pinned build and test requirements from PyPI, into the venv only (pip cache in the build
#    directory);
# 3. pip install --no-build-isolation of the source tree, scikit-build-core's build directory kept in
#    BUILD_DIR so that a second run rebuilds only what changed.
set(FIXTURE python_package)
include("${CMAKE_CURRENT_LIST_DIR}/venv_common.cmake")
venv_require(build_package.cmake PYTHON VENV SOURCE_DIR BUILD_DIR PIP_CACHE REQUIREMENTS)
venv_with_requirements()
# Two build jobs (the CI machine's cores); ctest runs this test alone (PROCESSORS 2).
set(ENV{CMAKE_BUILD_PARALLEL_LEVEL} 2)
run("pip install ${SOURCE_DIR}" "${vpy}" -m pip install --disable-pip-version-check --no-build-isolation --no-deps
    --cache-dir "${PIP_CACHE}" "--config-settings=build-dir=${BUILD_DIR}" "${SOURCE_DIR}")
run("import badatp" "${vpy}" -c "import badatp; print('badatp', badatp.__version__, badatp.__file__)")
# The same build as a wheel (the build directory is up to date: no compilation) for the venvs of other
# fixtures (python_traffic: traffic pins pandas < 3).
if(DEFINED WHEEL_DIR)
  file(REMOVE_RECURSE "${WHEEL_DIR}")
  run("pip wheel ${SOURCE_DIR}" "${vpy}" -m pip wheel --disable-pip-version-check --no-build-isolation --no-deps
      --cache-dir "${PIP_CACHE}" "--config-settings=build-dir=${BUILD_DIR}" -w "${WHEEL_DIR}" "${SOURCE_DIR}")
endif()
