# One library per pipeline stage; arrows point one way: core <- ecg, io <- render <- bench <- app,
# gui.
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
add_library(cardio_core STATIC ${CORE_SOURCES})
target_include_directories(cardio_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cardio_core PUBLIC Threads::Threads nlohmann_json::nlohmann_json)

file(GLOB ECG_SOURCES CONFIGURE_DEPENDS ecg/*.cpp)
add_library(cardio_ecg STATIC ${ECG_SOURCES})
target_link_libraries(cardio_ecg PUBLIC cardio_core PkgConfig::LIBUSB PkgConfig::SERIALPORT)

file(GLOB_RECURSE IO_SOURCES CONFIGURE_DEPENDS io/*.cpp)
add_library(cardio_io STATIC ${IO_SOURCES})
target_link_libraries(cardio_io PUBLIC cardio_core cardio_ecg
  PRIVATE VTK::CommonCore VTK::CommonDataModel VTK::IOImage OpenEXR::OpenEXR ZLIB::ZLIB
  ${DICOM_LIBRARIES} gdcmCommon PkgConfig::FFMPEG)
target_include_directories(cardio_io PRIVATE ${DICOM_INCLUDE_DIRS} ${GDCM_INCLUDE_DIRS})
# Where PresetLibrary finds data/presets unless CARDIO4D_DATA_DIR is set at run time.
target_compile_definitions(cardio_io PRIVATE CARDIO4D_DATA_DIR="${CARDIO4D_DATA_DIR}")

file(GLOB RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(cardio_render STATIC ${RENDER_SOURCES})
target_link_libraries(cardio_render PUBLIC cardio_core cardio_io
  VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::CommonTransforms VTK::FiltersCore
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingVolume VTK::RenderingVolumeOpenGL2
  VTK::InteractionStyle VTK::IOImage VTK::ChartsCore VTK::ViewsContext2D
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType OpenGL::GL cardio_shaders)
vtk_module_autoinit(TARGETS cardio_render MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::InteractionStyle
  VTK::RenderingContextOpenGL2 VTK::RenderingFreeType)

# Benchmark drivers, tables and plots: above render, so the engine never depends on them.
file(GLOB BENCH_SOURCES CONFIGURE_DEPENDS bench/*.cpp)
add_library(cardio_bench STATIC ${BENCH_SOURCES})
target_link_libraries(cardio_bench PUBLIC cardio_render VTK::ImagingCore)
vtk_module_autoinit(TARGETS cardio_bench MODULES
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2 VTK::RenderingContextOpenGL2
  VTK::RenderingFreeType)
