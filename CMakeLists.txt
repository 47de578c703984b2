cmake_minimum_required(VERSION 3.25)
project(slamr_workstation VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 23)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(SlamrWarnings)
include(SlamrTesting)
include(SlamrQtPch)
include(GNUInstallDirs)

# The version is written once, in project(VERSION); the binaries read it from this generated header.
configure_file(cmake/slamr_version.h.in ${CMAKE_BINARY_DIR}/generated/app/slamr_version.h @ONLY)
add_library(slamr_version INTERFACE)
target_include_directories(slamr_version INTERFACE ${CMAKE_BINARY_DIR}/generated)

# Where the public benchmark data lives: beside the clone, never inside it.
set(SLAMR_DATASETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/datasets"
    CACHE PATH "Folder holding intel.clf, fr079.clf, mit-csail.clf and relations")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Gui Svg Widgets SerialPort Test LinguistTools)
find_package(GTest REQUIRED)
find_package(yaml-cpp REQUIRED)  # Debian libyaml-cpp-dev
find_package(CLI11 2.1 REQUIRED CONFIG)  # Debian libcli11-dev (header only): parses `slamr`'s command line

# Include paths are written from the repository root so layering shows in every include.
include_directories(${CMAKE_CURRENT_SOURCE_DIR})
enable_testing()

add_subdirectory(core)
set(SLAMR_TOP_DIRS "widgets;app;tests;bench;fuzz" CACHE STRING "top-level folders to build")
foreach(dir ${SLAMR_TOP_DIRS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
include(SlamrUnityBuild)
slamr_unity_alone()
# Install rules, desktop integration and the Debian package (after the programs they install).
add_subdirectory(packaging)
