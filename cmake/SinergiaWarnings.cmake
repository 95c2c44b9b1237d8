# Warnings for every project target, through one interface target.
add_library(sinergia_warnings INTERFACE)
add_library(sinergia::warnings ALIAS sinergia_warnings)
target_compile_options(sinergia_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow=local -Wno-unused-parameter)
if(SINERGIA_WERROR)
  target_compile_options(sinergia_warnings INTERFACE -Werror)
endif()
