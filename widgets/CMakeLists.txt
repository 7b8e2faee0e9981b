# lps_widgets: Qt5 + VTK views. Knows model/, reaches inference/ only through its facade.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets Concurrent)
find_package(VTK REQUIRED COMPONENTS
  GUISupportQt RenderingOpenGL2 RenderingCore RenderingFreeType InteractionStyle CommonCore
  CommonDataModel FiltersSources)
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE LPS_WIDGET_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
# Pre-labelling runs the network: built only with LPS_WITH_INFERENCE (through the torch-free
# Predictor facade; LibTorch is private to lps_inference).
if(NOT LPS_WITH_INFERENCE)
  list(FILTER LPS_WIDGET_SOURCES EXCLUDE REGEX "/prelabel/")
endif()
add_library(lps_widgets STATIC ${LPS_WIDGET_SOURCES})
if(LPS_WITH_INFERENCE)
  target_link_libraries(lps_widgets PUBLIC lps_inference)
  target_compile_definitions(lps_widgets PUBLIC LPS_WITH_INFERENCE=1)
endif()
target_include_directories(lps_widgets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lps_widgets PUBLIC lps_model Qt5::Widgets Qt5::Concurrent
  VTK::GUISupportQt VTK::RenderingOpenGL2 VTK::RenderingCore VTK::RenderingFreeType
  VTK::InteractionStyle VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
# Registers the OpenGL2 and FreeType factories so that vtkRenderWindow::New gives a real window.
vtk_module_autoinit(TARGETS lps_widgets MODULES VTK::RenderingOpenGL2 VTK::RenderingFreeType
  VTK::InteractionStyle VTK::GUISupportQt)
