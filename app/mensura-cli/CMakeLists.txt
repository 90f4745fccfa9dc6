# mensura-cli: thin subcommands over mensura_core (one file each).
add_executable(mensura-cli
  main.cpp
  CommandLine.cpp
  MeasureCommand.cpp
  BenchCommand.cpp
)
target_link_libraries(mensura-cli PRIVATE mensura_core mensura_warnings)
install(TARGETS mensura-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
