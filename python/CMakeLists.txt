# The Python package badatp (pyproject.toml at the repository root; `pip install .`): the nanobind
# module badatp._badatp over the headers, the loader, the routes and the GRIB reader, the pure-Python
# part of python/badatp (installed by scikit-build-core's wheel.packages) and the manual's A306 data.
find_package(Python 3.10 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR AND NOT nanobind_ROOT)
  # nanobind from the Python environment that builds the module (pip install nanobind).
  execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                  OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE _badatp_nb)
  if(NOT _badatp_nb EQUAL 0)
    message(FATAL_ERROR "nanobind not found for ${Python_EXECUTABLE}: pip install nanobind")
  endif()
endif()
find_package(nanobind CONFIG REQUIRED)
foreach(t badatp::loader badatp::arrays badatp::route badatp::weather)
  if(NOT TARGET ${t})
    message(FATAL_ERROR "the Python module needs ${t} (Eigen 3.4, GeographicLib, ecCodes and the loader)")
  endif()
endforeach()

# NOMINSIZE: the build type's flags (pyproject.toml: -O3), not nanobind's default -Os (the numerical
# core is in the module's own translation units). NB_SUPPRESS_WARNINGS: nanobind's headers are system headers.
nanobind_add_module(_badatp NOMINSIZE NB_STATIC NB_SUPPRESS_WARNINGS
  src/module.cpp src/performance.cpp src/predict.cpp src/fleet.cpp src/bluesky.cpp src/ensemble.cpp src/real_flights.cpp)
target_link_libraries(_badatp PRIVATE badatp::loader badatp::arrays badatp::route badatp::weather)
target_compile_features(_badatp PRIVATE cxx_std_20)  # std::chrono calendar (the PTF date check)
if(BADATP_TOP_LEVEL)
  target_compile_options(_badatp PRIVATE ${BADATP_WARNINGS})
endif()

install(TARGETS _badatp LIBRARY DESTINATION badatp COMPONENT python)
# The manual's A306 example (Database() without a path) and the example flight plans.
install(FILES "${PROJECT_SOURCE_DIR}/data/A306__.OPF" "${PROJECT_SOURCE_DIR}/data/A306__.APF"
              "${PROJECT_SOURCE_DIR}/data/BADA.GPF" "${PROJECT_SOURCE_DIR}/data/SYNONYM.NEW"
        DESTINATION badatp/data COMPONENT python)
install(DIRECTORY "${PROJECT_SOURCE_DIR}/data/flight_plans" DESTINATION badatp/data COMPONENT python
        FILES_MATCHING PATTERN "*.json")
