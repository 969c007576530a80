# Configure, build and run tests/consumer against badatp, as ctest does it (cmake -P script, no shell).
#
#   cmake -DMODE=install|build-tree|subdirectory
#         -DBADATP_SOURCE_DIR=<badatp source> -DBADATP_BINARY_DIR=<badatp build> -DWORK_DIR=<scratch dir>
#         [-DCONFIG=<build type>] [-DCONSUMER_CONFIG=<build type>] [-DGENERATOR=<generator>] [-DCXX_COMPILER=<path>]
#         [-DCXX_FLAGS=<flags>] [-DLINKER_FLAGS=<flags>] [-DJOBS=<n>]
#         -P run_consumer.cmake
#
# install:      `cmake --install BADATP_BINARY_DIR --prefix WORK_DIR/prefix`, then find_package via CMAKE_PREFIX_PATH
# build-tree:   find_package via badatp_DIR=BADATP_BINARY_DIR (the export() of the build tree)
# subdirectory: add_subdirectory(BADATP_SOURCE_DIR)
cmake_minimum_required(VERSION 3.20)

foreach(var MODE BADATP_SOURCE_DIR BADATP_BINARY_DIR WORK_DIR)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_consumer.cmake: -D${var}=... is required")
  endif()
endforeach()
if(NOT CONFIG)
  set(CONFIG Release)
endif()
# The consumer project's own build type (default Debug): it proves the packaging (targets, include
# directories, link, the imported configurations of a Release or RelWithDebInfo badatp), not the
# optimiser. At -O2 -g its fleet program took 52 s to compile in each of the three modes, at -O0 18 s.
if(NOT CONSUMER_CONFIG)
  set(CONSUMER_CONFIG Debug)
endif()
if(NOT GENERATOR)
  set(GENERATOR Ninja)
endif()
if(NOT JOBS)
  set(JOBS 2)
endif()

set(consumer_src "${CMAKE_CURRENT_LIST_DIR}")
set(build "${WORK_DIR}/build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run step)
  string(REPLACE ";" " " shown "${ARGN}")
  message(STATUS "[${MODE}] ${step}: ${shown}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "[${MODE}] ${step} failed (${rc})")
  endif()
endfunction()

# The consumer must see only what this test hands it: no user/system package registry, no prefixes
# inherited from the environment of the outer build.
set(common_args
  -S "${consumer_src}" -B "${build}" -G "${GENERATOR}"
  "-DCMAKE_BUILD_TYPE=${CONSUMER_CONFIG}"
  "-DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF"
  "-DCMAKE_FIND_USE_SYSTEM_PACKAGE_REGISTRY=OFF"
  "-DBADATP_CONSUMER_DATA_DIR=${BADATP_SOURCE_DIR}/data")
if(CXX_COMPILER)
  list(APPEND common_args "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}")
endif()
if(CXX_FLAGS)
  list(APPEND common_args "-DCMAKE_CXX_FLAGS=${CXX_FLAGS}")
endif()
if(LINKER_FLAGS)
  list(APPEND common_args "-DCMAKE_EXE_LINKER_FLAGS=${LINKER_FLAGS}")
endif()
set(ENV{CMAKE_PREFIX_PATH} "")
unset(ENV{badatp_DIR})
unset(ENV{badatp_ROOT})

if(MODE STREQUAL "install")
  set(prefix "${WORK_DIR}/prefix")
  run(install "${CMAKE_COMMAND}" --install "${BADATP_BINARY_DIR}" --prefix "${prefix}" --config "${CONFIG}")
  file(GLOB_RECURSE cfg "${prefix}/*/badatpConfig.cmake")
  if(NOT cfg)
    message(FATAL_ERROR "[install] no badatpConfig.cmake under ${prefix}")
  endif()
  if(NOT EXISTS "${prefix}/include/badatp/badatp.hpp")
    message(FATAL_ERROR "[install] ${prefix}/include/badatp/badatp.hpp was not installed")
  endif()
  run(configure "${CMAKE_COMMAND}" ${common_args} -DBADATP_CONSUMER_MODE=package
      "-DCMAKE_PREFIX_PATH=${prefix}" "-DBADATP_EXPECTED_DIR=${prefix}")
elseif(MODE STREQUAL "build-tree")
  run(configure "${CMAKE_COMMAND}" ${common_args} -DBADATP_CONSUMER_MODE=package
      "-Dbadatp_DIR=${BADATP_BINARY_DIR}" "-DBADATP_EXPECTED_DIR=${BADATP_BINARY_DIR}")
elseif(MODE STREQUAL "subdirectory")
  run(configure "${CMAKE_COMMAND}" ${common_args} -DBADATP_CONSUMER_MODE=subdirectory
      "-DBADATP_SOURCE_DIR=${BADATP_SOURCE_DIR}")
else()
  message(FATAL_ERROR "run_consumer.cmake: unknown MODE '${MODE}'")
endif()

run(build "${CMAKE_COMMAND}" --build "${build}" --config "${CONSUMER_CONFIG}" --parallel "${JOBS}")

# Single- and multi-config generators place the executables differently.
foreach(name badatp_consumer badatp_consumer_fleet)
  set(exe "")
  foreach(candidate "${build}/${name}" "${build}/${CONSUMER_CONFIG}/${name}" "${build}/${name}.exe"
                    "${build}/${CONSUMER_CONFIG}/${name}.exe")
    if(NOT exe AND EXISTS "${candidate}")
      set(exe "${candidate}")
    endif()
  endforeach()
  if(NOT exe)
    message(FATAL_ERROR "[${MODE}] ${name} was not built in ${build}")
  endif()
  run(run "${exe}" "${BADATP_SOURCE_DIR}/data")
endforeach()
message(STATUS "[${MODE}] consumer OK")
