# Tamarin — shader hot-reload plugin host.
cmake_minimum_required(VERSION 3.25)
project(tamarin VERSION 0.1.0 LANGUAGES C CXX)

option(TAMARIN_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(TAMARIN_BUILD_TESTS "Build the test suite" ON)
# The libFuzzer targets of tests/fuzz/targets, in a build of their own configured with clang by
# tests/fuzz/fuzz.sh (the label fuzz runs it); every module is then built with ASan and UBSan.
option(TAMARIN_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Plugins land in one folder so the host finds them without installation.
set(TAMARIN_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)

# The installed layout (cmake --install build --prefix P): P/bin/tamarin, P/lib/tamarin/plugins,
# P/share/tamarin/{shaders,workspaces}, P/include/tamarin/plugin.h, the CMake package in
# P/lib/cmake/Tamarin and P/share/pkgconfig/tamarin-plugin.pc. The installed tamarin finds its
# plugins and shaders relative to itself (host/core/data_dirs.h).
include(GNUInstallDirs)
set(TAMARIN_INSTALL_PLUGINDIR ${CMAKE_INSTALL_LIBDIR}/tamarin/plugins)
set(TAMARIN_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/tamarin)
set(TAMARIN_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/Tamarin)
set(TAMARIN_INSTALL_FULL_PLUGINDIR ${CMAKE_INSTALL_FULL_LIBDIR}/tamarin/plugins)
set(TAMARIN_INSTALL_FULL_DATADIR ${CMAKE_INSTALL_FULL_DATADIR}/tamarin)

# Every dependency is a Debian 12 package; none is vendored.
find_package(PkgConfig REQUIRED)
pkg_check_modules(EPOXY REQUIRED IMPORTED_TARGET epoxy)
pkg_check_modules(EGL REQUIRED IMPORTED_TARGET egl)
# DEFLATE for the PNG encoder (image/png_codec.cpp): whole-buffer, several times faster than zlib.
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
find_package(glfw3 3.3 REQUIRED)
find_package(glm REQUIRED)
find_package(OpenImageIO 2.4 REQUIRED)
find_package(PNG 1.6 REQUIRED)
find_package(JPEG REQUIRED)
find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(assimp 5 REQUIRED)
find_package(pugixml 1.13 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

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

# The plugin SDK: the C header and its helpers, header only. Plugins inside and outside the
# tree use the same target (outside: find_package(Tamarin), or pkg-config tamarin-plugin).
add_library(tamarin_plugin_api INTERFACE)
add_library(tamarin::plugin_api ALIAS tamarin_plugin_api)
set_target_properties(tamarin_plugin_api PROPERTIES EXPORT_NAME plugin_api)
target_include_directories(tamarin_plugin_api INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/host/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(tamarin_plugin_api INTERFACE c_std_99)

# A technique plugin: a MODULE library (dlopen only) with nothing exported but the entry point.
# Built-in plugins (no OUTPUT_DIR) are installed; test plugins are not.
function(tamarin_add_plugin name)
  cmake_parse_arguments(P "" "OUTPUT_DIR" "SOURCES" ${ARGN})
  add_library(${name} MODULE ${P_SOURCES})
  if(NOT P_OUTPUT_DIR)
    set(P_OUTPUT_DIR ${TAMARIN_PLUGIN_DIR})
    install(TARGETS ${name} LIBRARY DESTINATION ${TAMARIN_INSTALL_PLUGINDIR})
  endif()
  target_link_libraries(${name} PRIVATE tamarin::plugin_api)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/plugins/common)
  set_target_properties(${name} PROPERTIES PREFIX "" C_STANDARD 99 C_STANDARD_REQUIRED ON
    C_VISIBILITY_PRESET hidden CXX_VISIBILITY_PRESET hidden
    LIBRARY_OUTPUT_DIRECTORY ${P_OUTPUT_DIR})
  target_link_libraries(${name} PRIVATE m)  # reference shading uses libm
  tamarin_set_warnings(${name})
endfunction()

if(TAMARIN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TAMARIN_FUZZ needs clang (libFuzzer); configure with CXX=clang++-14 (tests/fuzz/fuzz.sh does)")
  endif()
  # fuzzer-no-link: coverage counters in every module; only the targets link libFuzzer's main.
  # No recovery: undefined behaviour aborts, so libFuzzer reports it as a crash with its input.
  add_compile_options(-fsanitize=address,undefined,fuzzer-no-link -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(host)
add_subdirectory(plugins)
add_subdirectory(cmake)

# Every built-in plugin (each folder of plugins/), gathered here so that nothing else lists them:
# tests that load the seeds depend on tamarin_plugins.
add_custom_target(tamarin_plugins)
get_property(plugin_subdirs DIRECTORY plugins PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS plugin_subdirs)
  get_property(plugin_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  if(plugin_targets)
    add_dependencies(tamarin_plugins ${plugin_targets})
  endif()
endforeach()

# What ./run.sh builds: the executable and every built-in plugin, not the test suite.
add_custom_target(tamarin_runtime)
add_dependencies(tamarin_runtime tamarin tamarin_plugins)

if(TAMARIN_FUZZ)
  add_subdirectory(tests/fuzz/targets)
endif()

if(TAMARIN_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
