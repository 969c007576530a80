add_executable(ptf-generator ptf_generator.cpp)
target_link_libraries(ptf-generator PRIVATE badatp::loader fmt::fmt)
target_compile_definitions(ptf-generator PRIVATE BADATP_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
target_compile_options(ptf-generator PRIVATE ${BADATP_WARNINGS})
