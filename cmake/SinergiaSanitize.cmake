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
