# lps_inference: LibTorch EfficientLPS modules, HDF5 weights and the torch-free Predictor facade.
# Torch is found by the top-level CMakeLists.txt (imported targets are directory-scoped).
file(GLOB_RECURSE LPS_INFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(lps_inference STATIC ${LPS_INFERENCE_SOURCES})
target_include_directories(lps_inference PUBLIC ${CMAKE_SOURCE_DIR})
target_include_directories(lps_inference SYSTEM PUBLIC ${TORCH_INCLUDE_DIRS}
                           PRIVATE ${HDF5_INCLUDE_DIRS})
separate_arguments(LPS_TORCH_CXX_FLAGS UNIX_COMMAND "${TORCH_CXX_FLAGS}")
target_compile_options(lps_inference PUBLIC ${LPS_TORCH_CXX_FLAGS})
target_link_libraries(lps_inference
  PUBLIC lps_model ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json
  PRIVATE ${HDF5_CXX_LIBRARIES})
set_target_properties(lps_inference PROPERTIES POSITION_INDEPENDENT_CODE ON)
