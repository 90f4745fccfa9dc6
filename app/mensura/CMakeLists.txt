add_executable(mensura main.cpp)
target_link_libraries(mensura PRIVATE mensura_ui mensura_warnings)
install(TARGETS mensura RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
