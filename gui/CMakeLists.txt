if(CARDIO4D_BUILD_GUI)
  set(BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
  file(GLOB GUI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  add_library(cardio_gui STATIC ${GUI_SOURCES}
    ${BACKENDS}/imgui_impl_glfw.cpp ${BACKENDS}/imgui_impl_opengl3.cpp)
  target_include_directories(cardio_gui PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
    PRIVATE /usr/include/imgui/backends)
  target_link_libraries(cardio_gui PUBLIC cardio_render glfw PkgConfig::IMGUI OpenGL::GL ${CMAKE_DL_LIBS})
endif()
