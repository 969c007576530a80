# ctest fixture python_traffic (python/tests.cmake): a venv of the build directory with traffic 2.13 and
# its pandas < 3 (python/tests/requirements-traffic.txt, pinned) and the badatp wheel that the fixture
# python_package built, for badatp.traffic's tests against traffic itself.
#   cmake -DPYTHON=python3 -DVENV=<dir> -DWHEEL_DIR=<dir> -DPIP_CACHE=<dir> -DREQUIREMENTS=<file> -P traffic_venv.cmake
set(FIXTURE python_traffic)
include("${CMAKE_CURRENT_LIST_DIR}/venv_common.cmake")
venv_require(traffic_venv.cmake PYTHON VENV WHEEL_DIR PIP_CACHE REQUIREMENTS)
venv_with_requirements()
file(GLOB wheels "${WHEEL_DIR}/badatp-*.whl")
list(LENGTH wheels n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "python_traffic: expected one badatp wheel in ${WHEEL_DIR}, found ${n}")
endif()
run("badatp wheel" "${vpy}" -m pip install --disable-pip-version-check --no-deps --force-reinstall --cache-dir "${PIP_CACHE}" ${wheels})
run("import badatp.traffic" "${vpy}" -c "import traffic, pandas, badatp.traffic; print('traffic', traffic.__version__, 'pandas', pandas.__version__)")
