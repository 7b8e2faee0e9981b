# Fuzz targets, one per parser of outside input (targets/*.cpp), over one shared mutation engine.
# test_fuzz runs each target's seeds and their deterministic variants under CTest (label unit;
# under -DLPS_SANITIZE=address,undefined this is the sanitised fuzz run). With -DLPS_FUZZ=ON and
# clang, each target also builds as a libFuzzer executable fuzz_<name>:
#   LPS_FUZZ_SEED_DIR=/tmp/seeds build/tests/fuzz/test_fuzz     # the seed corpora
#   build/tests/fuzz/fuzz_pcd /tmp/seeds/Pcd -max_total_time=600
file(GLOB LPS_FUZZ_TARGETS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*.cpp)

lps_add_gtest(test_fuzz
  SOURCES Mutations.cpp ScratchFiles.cpp FuzzHarness.cpp AllocationGuard.cpp ${LPS_FUZZ_TARGETS}
  LIBS lps_model
  LABELS unit
  PROPERTIES TIMEOUT 900
    # Under ASan a request past 256 MiB aborts (test_fuzz's own guard is off there).
    ENVIRONMENT "ASAN_OPTIONS=max_allocation_size_mb=256:allocator_may_return_null=0:detect_leaks=1")

# The HDF5 weights file goes through lps_inference (LibTorch), so it has an executable of its own.
if(LPS_WITH_INFERENCE)
  file(GLOB LPS_FUZZ_NETWORK_TARGETS CONFIGURE_DEPENDS
       ${CMAKE_CURRENT_SOURCE_DIR}/network_targets/*.cpp)
  lps_add_gtest(test_fuzz_network
    SOURCES Mutations.cpp ScratchFiles.cpp FuzzHarness.cpp AllocationGuard.cpp
            ${LPS_FUZZ_NETWORK_TARGETS}
    LIBS lps_inference lps_model
    LABELS slow
    PROPERTIES TIMEOUT 900
      ENVIRONMENT "ASAN_OPTIONS=max_allocation_size_mb=256:allocator_may_return_null=0")
endif()

if(LPS_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "LPS_FUZZ=ON needs clang (e.g. -DCMAKE_CXX_COMPILER=clang++)")
  endif()
  foreach(target_source ${LPS_FUZZ_TARGETS})
    get_filename_component(target_name ${target_source} NAME_WE)
    add_executable(${target_name} ${target_source} Mutations.cpp ScratchFiles.cpp)
    target_compile_definitions(${target_name} PRIVATE LPS_LIBFUZZER)
    target_compile_options(${target_name} PRIVATE -fsanitize=fuzzer)
    target_link_options(${target_name} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(${target_name} PRIVATE lps_test_support lps_model)
  endforeach()
endif()
