add_library(lps_cli_support STATIC lps/CliSupport.cpp lps/ScanInput.cpp)
target_link_libraries(lps_cli_support PUBLIC lps_model CLI11::CLI11)

add_executable(lps lps/main.cpp lps/InfoCommand.cpp lps/ProjectCommand.cpp)
target_link_libraries(lps PRIVATE lps_cli_support lps_model nlohmann_json::nlohmann_json)

if(LPS_BUILD_GUI)
  add_executable(lps-studio studio/main.cpp)
  target_link_libraries(lps-studio PRIVATE lps_widgets lps_model)
endif()
