find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for every suite (test data location, temporary folders).
add_library(lps_test_support INTERFACE)
target_include_directories(lps_test_support INTERFACE ${CMAKE_SOURCE_DIR})
target_compile_definitions(lps_test_support INTERFACE
  LPS_SHARED_DATA_DIR="${LPS_SHARED_DATA_DIR}"
  LPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LPS_BINARY_DIR="${CMAKE_BINARY_DIR}")

# lps_add_gtest(NAME SOURCES... LIBS ...): one test executable, its tests registered with CTest.
function(lps_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE lps_test_support GTest::gtest GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
endfunction()

file(GLOB LPS_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${LPS_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
