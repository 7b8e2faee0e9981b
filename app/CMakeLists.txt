add_library(lps_cli_support STATIC lps/CliSupport.cpp lps/ScanInput.cpp lps/ProcessGroup.cpp
            lps/BatchSharding.cpp lps/BatchMemory.cpp lps/StatsReport.cpp lps/AssistInput.cpp)
target_link_libraries(lps_cli_support PUBLIC lps_model CLI11::CLI11 nlohmann_json::nlohmann_json)
# MPI (Debian's OpenMPI): `mpirun -np N lps predict|eval ...` shards by rank and gathers figures
# on rank 0 (lps/ProcessGroup.cpp). Without it --shard K/N still splits the work. VTK's config
# may have run FindMPI already; asking again for C reuses its cached result.
find_package(MPI COMPONENTS C QUIET)
option(LPS_WITH_MPI "Build lps with MPI (default: when MPI is found)" ${MPI_C_FOUND})
if(LPS_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
  target_link_libraries(lps_cli_support PRIVATE MPI::MPI_C)
  target_compile_definitions(lps_cli_support PRIVATE LPS_WITH_MPI=1)
endif()

# Every lps/*Command.cpp registers one subcommand (see lps/Subcommands.h).
file(GLOB LPS_CLI_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lps/*Command.cpp)
add_executable(lps lps/main.cpp ${LPS_CLI_COMMANDS})
target_link_libraries(lps PRIVATE lps_cli_support lps_model)
# Subcommands that run the network live in lps/network/ and need lps_inference.
if(LPS_WITH_INFERENCE)
  file(GLOB LPS_CLI_NETWORK_COMMANDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lps/network/*Command.cpp)
  target_sources(lps PRIVATE ${LPS_CLI_NETWORK_COMMANDS})
  target_link_libraries(lps PRIVATE lps_inference)
endif()

if(LPS_BUILD_GUI)
  # Which features the studio's window has (the window knows none of them): lps-studio and the
  # GUI tests make the same window.
  add_library(lps_studio_features STATIC studio/StudioFeatures.cpp studio/StudioFeatures.h)
  target_link_libraries(lps_studio_features PUBLIC lps_widgets)
  file(GLOB LPS_STUDIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.cpp
       ${CMAKE_CURRENT_SOURCE_DIR}/studio/*.h)
  list(FILTER LPS_STUDIO_SOURCES EXCLUDE REGEX "/studio/StudioFeatures\\.(cpp|h)$")
  add_executable(lps-studio ${LPS_STUDIO_SOURCES})
  set_target_properties(lps-studio PROPERTIES AUTOMOC ON)
  target_link_libraries(lps-studio PRIVATE lps_studio_features lps_widgets lps_model)
endif()
