# Warnings for project code only; third-party headers come in as SYSTEM includes.
add_library(wltcl_warnings INTERFACE)
add_library(wltcl::warnings ALIAS wltcl_warnings)
target_compile_options(wltcl_warnings INTERFACE
  $<$<COMPILE_LANGUAGE:CXX>:-Wall -Wextra -Wpedantic>)
