# The umockdev bridge needs libumockdev (a test-time dependency), so it is built only for
# the test suite and the benchmarks.
if(UMOCKDEV_FOUND)
  add_library(phosphor_sim_umockdev umockdev_bridge.cpp)
  add_library(phosphor::sim_umockdev ALIAS phosphor_sim_umockdev)
  target_link_libraries(phosphor_sim_umockdev PUBLIC phosphor::sim PRIVATE PkgConfig::UMOCKDEV)
  phosphor_target_defaults(phosphor_sim_umockdev)

  # Runs a program with libumockdev-preload.so.0 loaded (what umockdev-wrapper does); in a
  # sanitizer build the ASan runtime must precede it in LD_PRELOAD.
  set(PHOSPHOR_ASAN_RUNTIME "")
  if(PHOSPHOR_SANITIZE)
    execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libasan.so
      OUTPUT_VARIABLE PHOSPHOR_ASAN_RUNTIME OUTPUT_STRIP_TRAILING_WHITESPACE)
  endif()
  configure_file(umockdev-run.sh.in ${PROJECT_BINARY_DIR}/umockdev-run.sh @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  set(PHOSPHOR_UMOCKDEV_RUN ${PROJECT_BINARY_DIR}/umockdev-run.sh CACHE INTERNAL "umockdev launcher")
endif()
