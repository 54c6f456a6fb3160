# Tamarin — shader hot-reload plugin host.
cmake_minimum_required(VERSION 3.25)
project(tamarin VERSION 0.1.0 LANGUAGES C CXX)

option(TAMARIN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TAMARIN_BUILD_TESTS "Build the test suite" ON)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Plugins land in one folder so the host finds them without installation.
set(TAMARIN_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)

# Every dependency is a Debian 12 package; none is vendored.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp 5 REQUIRED)

# Warnings are set per target, never globally, so consumers of our headers are unaffected.
function(tamarin_set_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
    -Wno-sign-conversion $<$<BOOL:${TAMARIN_WERROR}>:-Werror>)
endfunction()

# A host module: a static library named tamarin_<name>, C++20, position independent so
# test plugins and the executable can share it.
function(tamarin_add_module name)
  cmake_parse_arguments(M "" "" "SOURCES;PUBLIC_LIBS;PRIVATE_LIBS" ${ARGN})
  add_library(tamarin_${name} STATIC ${M_SOURCES})
  add_library(tamarin::${name} ALIAS tamarin_${name})
  target_compile_features(tamarin_${name} PUBLIC cxx_std_20)
  set_target_properties(tamarin_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_include_directories(tamarin_${name} PUBLIC ${PROJECT_SOURCE_DIR}/host
                                                    ${PROJECT_SOURCE_DIR}/host/include)
  target_link_libraries(tamarin_${name} PUBLIC ${M_PUBLIC_LIBS} PRIVATE ${M_PRIVATE_LIBS})
  tamarin_set_warnings(tamarin_${name})
endfunction()

# A technique plugin: a MODULE library (dlopen only) with nothing exported but the entry point.
function(tamarin_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR" "SOURCES" ${ARGN})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${TAMARIN_PLUGIN_DIR})
  endif()
  add_library(${name} MODULE ${P_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/host/include
                                             ${PROJECT_SOURCE_DIR}/plugins/common)
  set_target_properties(${name} PROPERTIES PREFIX "" C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  target_link_libraries(${name} PRIVATE m)  # reference shading uses libm
  tamarin_set_warnings(${name})
endfunction()

add_subdirectory(host)
add_subdirectory(plugins)

if(TAMARIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
