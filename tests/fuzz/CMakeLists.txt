# libFuzzer harnesses (BADATP_FUZZ=ON): one executable per reader plus the whole Database, built
# with -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all. The loader is instrumented too.
# Use a separate build directory: tests/fuzz/run-fuzzers.sh configures build-fuzz/ with clang.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BADATP_FUZZ=ON needs clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++ "
                      "(tools/install-deps.sh --fuzz installs it)")
endif()
include(${CMAKE_CURRENT_SOURCE_DIR}/harnesses.cmake)
set(BADATP_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
target_compile_options(badatp_loader PRIVATE ${BADATP_FUZZ_SANITIZERS} -fsanitize=fuzzer-no-link)
foreach(h IN LISTS BADATP_FUZZ_HARNESSES)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE badatp::loader badatp::route)
  target_compile_options(fuzz_${h} PRIVATE ${BADATP_WARNINGS} ${BADATP_FUZZ_SANITIZERS} -fsanitize=fuzzer)
  target_link_options(fuzz_${h} PRIVATE ${BADATP_FUZZ_SANITIZERS} -fsanitize=fuzzer)
endforeach()
