# lps_model: plain C++ (no Qt widgets, no LibTorch). Sources are listed per concept folder.
file(GLOB_RECURSE LPS_MODEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lps_model STATIC ${LPS_MODEL_SOURCES})
# nuScenes panoptic .npz files are zip archives (model/nuscenes/ZipArchive.cpp).
find_library(LPS_LIBZIP_LIBRARY zip REQUIRED)
target_include_directories(lps_model PUBLIC ${CMAKE_SOURCE_DIR})
# OpenCV is PRIVATE: no public header of model/ includes it (PNG bytes and plain pixel buffers
# cross the interface instead of cv::Mat).
target_link_libraries(lps_model
  PUBLIC Eigen3::Eigen yaml-cpp Threads::Threads
  PRIVATE lps_opencv ${HDF5_CXX_LIBRARIES} ${LPS_LIBZIP_LIBRARY} SQLite::SQLite3)
target_include_directories(lps_model SYSTEM PRIVATE ${HDF5_INCLUDE_DIRS})
set_target_properties(lps_model PROPERTIES POSITION_INDEPENDENT_CODE ON)
# A local that hides a member or an outer variable, and an implicit conversion that may change a
# value (a count turned into a float, a double into an int), are warnings here (third-party
# headers are SYSTEM includes, so theirs stay silent); model/ has none of either.
target_compile_options(lps_model PRIVATE -Wshadow -Wconversion)
# The checkout's absolute paths go to the one file that uses them: in every other object they
# would make each clone's compile unique and miss ccache (CCACHE_BASEDIR only rewrites paths in
# include and source arguments, not in macro values).
set_property(SOURCE io/ResourcePaths.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  LPS_SOURCE_RESOURCE_DIR="${CMAKE_SOURCE_DIR}/resources"
  LPS_INSTALL_RESOURCE_DIR="${CMAKE_INSTALL_PREFIX}/share/lps-studio")
# Lets the compiler turn the branch-free float selects and square roots of these loops into
# vector code. Values are unchanged: the flags only drop floating-point exception flags and errno.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU")
  set_source_files_properties(projection/ProjectionMethods.cpp projection/RangeImage.cpp
    backprojection/KnnBackProjector.cpp PROPERTIES COMPILE_OPTIONS "-fno-trapping-math;-fno-math-errno")
endif()
