cmake_minimum_required(VERSION 3.18)
# Debian's VTK 9.1 config needs C enabled and MPI found before VTK, else VTK::mpi fails.
project(cardio4d VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(CARDIO4D_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CARDIO4D_BUILD_GUI "Build the GLFW/ImGui workstation window" ON)

find_package(Threads REQUIRED)
find_package(MPI COMPONENTS C)
find_package(VTK 9.1 REQUIRED COMPONENTS
  CommonCore CommonDataModel CommonExecutionModel CommonMath CommonTransforms
  FiltersCore IOImage ImagingCore
  RenderingCore RenderingOpenGL2 RenderingVolume RenderingVolumeOpenGL2
  InteractionStyle ChartsCore ViewsContext2D RenderingContextOpenGL2 RenderingFreeType)
# vtk-dicom (on GDCM): DICOM scanning, reading and writing; its config needs VTK found first.
find_package(DICOM REQUIRED)
# GDCM itself only for what vtk-dicom does not expose: its message streams.
find_package(GDCM REQUIRED)
find_package(OpenGL REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(ZLIB REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBUSB REQUIRED IMPORTED_TARGET libusb-1.0)
pkg_check_modules(SERIALPORT REQUIRED IMPORTED_TARGET libserialport)
# MP4/H.264 movie export (io/export/MovieWriter): Debian's FFmpeg 5.1.
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
if(CARDIO4D_BUILD_GUI)
  find_package(glfw3 REQUIRED)
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()

set(CARDIO4D_SAMPLE_DIR "${CMAKE_SOURCE_DIR}/.cache/samples" CACHE PATH
    "Where scripts/fetch-sample-data.sh puts the real head CT and ECG")
set(CARDIO4D_DATA_DIR "${CMAKE_SOURCE_DIR}/data" CACHE PATH
    "The folder holding presets/ (transfer functions, window/level); CARDIO4D_DATA_DIR in the environment overrides it")

add_compile_options(-Wall -Wextra)

add_subdirectory(src)
add_subdirectory(shaders)
add_subdirectory(gui)
add_subdirectory(src/app)

if(CARDIO4D_BUILD_TESTS)
  find_package(GTest REQUIRED)
  enable_testing()
  add_subdirectory(tests)
endif()
