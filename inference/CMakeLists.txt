# lps_inference: LibTorch EfficientLPS modules, HDF5 weights and the torch-free facades
# (Predictor, Trainer, WeightsFile, the pseudo-label commands). Torch is found by the top-level
# CMakeLists.txt (imported targets are directory-scoped) and is PRIVATE here: no public header
# includes it, so the widgets and the app compile without its include paths and flags.
file(GLOB_RECURSE LPS_INFERENCE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)

# LibTorch's usage requirements in one target: lps_inference links it PRIVATE, and tests of
# inference internals (modules, losses, weights IO) link it explicitly.
add_library(lps_torch INTERFACE)
target_include_directories(lps_torch SYSTEM INTERFACE ${TORCH_INCLUDE_DIRS})
separate_arguments(LPS_TORCH_CXX_FLAGS UNIX_COMMAND "${TORCH_CXX_FLAGS}")
target_compile_options(lps_torch INTERFACE ${LPS_TORCH_CXX_FLAGS})
target_link_libraries(lps_torch INTERFACE ${TORCH_LIBRARIES})

add_library(lps_inference STATIC ${LPS_INFERENCE_SOURCES})
target_include_directories(lps_inference PUBLIC ${CMAKE_SOURCE_DIR}
                           PRIVATE ${HDF5_INCLUDE_DIRS})
target_link_libraries(lps_inference
  PUBLIC lps_model
  PRIVATE lps_torch lps_opencv nlohmann_json::nlohmann_json ${HDF5_CXX_LIBRARIES})
set_target_properties(lps_inference PROPERTIES POSITION_INDEPENDENT_CODE ON)
