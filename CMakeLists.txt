cmake_minimum_required(VERSION 3.18)
# Debian's VTK config needs C enabled (its MPI::MPI_C target).
project(LPSStudio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_C_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

option(LPS_BUILD_GUI "Build the Qt/VTK GUI (lps-studio, lps_widgets)" ON)
option(LPS_BUILD_TESTS "Build tests and benchmarks" ON)
# Without it: no LibTorch, no network commands in lps, no pre-labelling in the GUI, no tests of
# the network (e.g. for a quick sanitizer build of model/ and its tests).
option(LPS_WITH_INFERENCE "Build the EfficientLPS network (lps_inference, needs LibTorch)" ON)
# Sanitizers for every target, e.g. -DLPS_SANITIZE=address,undefined (app/scripts/sanitize.sh).
set(LPS_SANITIZE "" CACHE STRING "Comma-separated -fsanitize= list (empty: none)")
# libFuzzer executables of the fuzz targets (tests/fuzz), clang only.
option(LPS_FUZZ "Build the fuzz targets as libFuzzer executables (clang)" OFF)

# Path of the shared test data (real scans); tests skip when it is absent.
set(LPS_SHARED_DATA_DIR "${CMAKE_SOURCE_DIR}/../shared/data" CACHE PATH "Folder with real test data")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
# OpenCV is an implementation detail (PNG plots, image resizing): targets that use it link this
# themselves; no public header of ours includes it.
add_library(lps_opencv INTERFACE)
target_include_directories(lps_opencv SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(lps_opencv INTERFACE ${OpenCV_LIBS})
find_package(HDF5 REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# The project database (model/workflow/ProjectDatabase): review state and scan locks.
find_package(SQLite3 REQUIRED)

add_compile_options(-Wall -Wextra)
# Status and Result are [[nodiscard]]: a dropped error is a build failure, not a warning.
add_compile_options(-Werror=unused-result)
if(LPS_SANITIZE)
  # No recovery: the first report fails the test that triggered it.
  add_compile_options(-fsanitize=${LPS_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${LPS_SANITIZE})
endif()
if(LPS_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage for libFuzzer in every library
endif()

# Imported targets are directory-scoped: find the big frameworks here so every folder sees them.
if(LPS_WITH_INFERENCE)
  find_package(Torch QUIET)
  if(NOT Torch_FOUND)
    message(FATAL_ERROR "LPS_WITH_INFERENCE is ON but LibTorch was not found (Torch_DIR: "
      "'${Torch_DIR}'). Install LibTorch and pass -DTorch_DIR=<libtorch>/share/cmake/Torch, or "
      "configure with -DLPS_WITH_INFERENCE=OFF to build without the network (no lps "
      "predict/train/pseudo, no pre-labelling in lps-studio).")
  endif()
  # LibTorch stays private to lps_inference, but a LibTorch built for the old C++ ABI needs that
  # ABI in every translation unit, or std::string could not cross the facade.
  if(TORCH_CXX_FLAGS MATCHES "_GLIBCXX_USE_CXX11_ABI=0")
    add_compile_definitions(_GLIBCXX_USE_CXX11_ABI=0)
  endif()
endif()
message(STATUS "LPS_WITH_INFERENCE: ${LPS_WITH_INFERENCE}")
if(LPS_BUILD_GUI)
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Concurrent Test)
endif()

add_subdirectory(model)
if(LPS_WITH_INFERENCE)
  add_subdirectory(inference)
endif()
if(LPS_BUILD_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)

if(LPS_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
