# Warnings, assertions and sanitizers for every Mensura target (not for third-party code).

# Release keeps assertions: the tests run on Release, and asserts are part of what they check.
string(REPLACE "-DNDEBUG" "" CMAKE_CXX_FLAGS_RELEASE "${CMAKE_CXX_FLAGS_RELEASE}")
string(REPLACE "-DNDEBUG" "" CMAKE_C_FLAGS_RELEASE "${CMAKE_C_FLAGS_RELEASE}")

add_library(mensura_warnings INTERFACE)
target_compile_options(mensura_warnings INTERFACE -Wall -Wextra -Wpedantic)

if(MENSURA_SANITIZE)
  set(_san -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_compile_options(${_san})
  add_link_options(${_san})
endif()

find_program(MENSURA_CCACHE ccache)
if(MENSURA_CCACHE AND NOT DEFINED CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${MENSURA_CCACHE}")
endif()
