# lps_widgets: Qt5 + VTK views. Knows model/, reaches inference/ only through its facade.
find_package(Qt5 5.15 REQUIRED COMPONENTS Widgets)
set(CMAKE_AUTOMOC ON)
file(GLOB_RECURSE LPS_WIDGET_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/*.h)
add_library(lps_widgets STATIC ${LPS_WIDGET_SOURCES})
target_include_directories(lps_widgets PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(lps_widgets PUBLIC lps_model Qt5::Widgets)
