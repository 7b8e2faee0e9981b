find_package(GTest REQUIRED)
include(GoogleTest)

# Shared helpers for every suite (test data location, temporary folders). The checkout's
# absolute paths are compiled into TestPaths.cpp alone, so that every other test object is the
# same in any clone and a fresh checkout finds it in ccache.
add_library(lps_test_support STATIC support/TestPaths.cpp)
target_include_directories(lps_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lps_test_support PUBLIC GTest::gtest)
set_property(SOURCE support/TestPaths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  LPS_SHARED_DATA_DIR="${LPS_SHARED_DATA_DIR}"
  LPS_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  LPS_BINARY_DIR="${CMAKE_BINARY_DIR}")

# Every executable of the unit tier: `cmake --build B --target lps_unit_tests` builds just what
# `ctest -L unit` runs (app/scripts/sanitize.sh builds only this).
add_custom_target(lps_unit_tests)

# lps_add_gtest(NAME SOURCES... LIBS... LABELS tier [data] [PROPERTIES...]): one test executable,
# its tests registered with CTest under its labels. The tier is one of
#   unit  no display, no data outside the repo needed to pass, seconds each;
#   gui   real widgets (run under xvfb-run; they skip without a display);
#   slow  trains or runs the network end to end (minutes);
# and `data` is added when some of its tests read ../shared/data (they skip without it).
# Run one tier with `./test.sh -L unit`, everything but the data tests with `./test.sh -LE data`.
function(lps_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;PROPERTIES;LABELS" ${ARGN})
  set(tiers ${ARG_LABELS})
  list(FILTER tiers INCLUDE REGEX "^(unit|gui|slow)$")
  list(LENGTH tiers tier_count)
  if(NOT tier_count EQUAL 1)
    message(FATAL_ERROR "${name}: LABELS needs exactly one of unit, gui, slow (got '${ARG_LABELS}')")
  endif()
  add_executable(${name} ${ARG_SOURCES})
  if(tiers STREQUAL "unit")
    add_dependencies(lps_unit_tests ${name})
  endif()
  target_link_libraries(${name} PRIVATE lps_test_support GTest::gtest GTest::gtest_main ${ARG_LIBS})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${ARG_PROPERTIES})
  # gtest_discover_tests flattens list-valued PROPERTIES, so the labels (a list) are set by a
  # script CTest runs after the discovered tests' own (it names them in ${name}_TESTS).
  set(script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE ${script} "if(${name}_TESTS)\n  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\nendif()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${script})
endfunction()

file(GLOB LPS_TEST_AREAS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(area ${LPS_TEST_AREAS})
  if(IS_DIRECTORY ${area} AND EXISTS ${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
