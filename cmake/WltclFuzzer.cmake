# wltcl_add_fuzzer(<name> SOURCES <files...> INCLUDES <dirs...> DEPENDS <files...> LIBS <-lname...>)
#
# A libFuzzer target under ASan/UBSan, built with clang++ from the parsers' own sources (so the
# project itself may build with GCC), and a short run of it in ctest (label unit). Without
# clang++ or with WLTCL_FUZZ off, nothing is built and configure says so.
option(WLTCL_FUZZ "Build the fuzzers with clang++ and run them briefly in ctest" ON)
if(WLTCL_FUZZ)
  find_program(WLTCL_CLANGXX NAMES clang++ clang++-14)
endif()

function(wltcl_add_fuzzer name)
  cmake_parse_arguments(ARG "" "MAX_LEN;RUNS" "SOURCES;INCLUDES;DEPENDS;LIBS" ${ARGN})
  if(NOT WLTCL_FUZZ)
    return()
  endif()
  if(NOT WLTCL_CLANGXX)
    message(STATUS "WLTCL_FUZZ: no clang++ found, ${name} is not built")
    return()
  endif()
  set(fuzzer "${PROJECT_BINARY_DIR}/bin/${name}")
  set(includes ${ARG_INCLUDES})
  list(REMOVE_DUPLICATES includes)
  list(TRANSFORM includes PREPEND "-I")
  add_custom_command(OUTPUT "${fuzzer}"
    COMMAND "${WLTCL_CLANGXX}" -std=c++17 -O1 -g -fno-omit-frame-pointer
            -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined
            -DFUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
            ${includes} ${ARG_SOURCES} ${ARG_LIBS} -o "${fuzzer}"
    DEPENDS ${ARG_SOURCES} ${ARG_DEPENDS}
    COMMAND_EXPAND_LISTS
    COMMENT "Building ${name} with clang++ and libFuzzer")
  add_custom_target(${name} ALL DEPENDS "${fuzzer}")
  add_test(NAME ${name}_short_run
           COMMAND "${fuzzer}" -runs=${ARG_RUNS} -max_total_time=60 -seed=1 -max_len=${ARG_MAX_LEN} -rss_limit_mb=2048)
  set_tests_properties(${name}_short_run PROPERTIES LABELS unit TIMEOUT 300)
endfunction()
