# SINERGIA_SANITIZE=address|thread instruments every target of the build.
if(SINERGIA_SANITIZE STREQUAL "address")
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  # Eigen stops trusting glibc's 16-byte-aligned malloc under __SANITIZE_ADDRESS__ and offsets its
  # blocks by hand; OMPL (Debian's, not instrumented) frees blocks of the same template functions
  # with plain free(), and whichever copy of an inline Eigen function the dynamic linker picks
  # serves both: "attempting free on address which was not malloc()-ed" in JacobiSVD inside
  # OMPL's projections. Keep the uninstrumented layout (what OMPL was built with).
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
  add_link_options(-fsanitize=address,undefined)
elseif(SINERGIA_SANITIZE STREQUAL "thread")
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
elseif(NOT SINERGIA_SANITIZE STREQUAL "")
  message(FATAL_ERROR "SINERGIA_SANITIZE must be empty, 'address' or 'thread', not '${SINERGIA_SANITIZE}'")
endif()

# A program that draws with OpenGL (the window, the GUI tests): in an ASan build its modules stay
# loaded until exit (scripts/sanitizers/keep_modules_loaded.cpp), so that the GL driver's blocks,
# referenced from its own data, are not reported as leaks of "<unknown module>" once it is unloaded.
function(sinergia_keep_modules_loaded target)
  if(SINERGIA_SANITIZE STREQUAL "address")
    target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/scripts/sanitizers/keep_modules_loaded.cpp)
    target_link_options(${target} PRIVATE -Wl,--export-dynamic-symbol=dlclose)
  endif()
endfunction()
