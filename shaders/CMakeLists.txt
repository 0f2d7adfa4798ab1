# GLSL files are embedded at build time into a name -> source table; ShaderLibrary joins them
# with its small #include step at run time.
file(GLOB GLSL_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.glsl
     ${CMAKE_CURRENT_SOURCE_DIR}/*.vert ${CMAKE_CURRENT_SOURCE_DIR}/*.frag)
set(EMBEDDED ${CMAKE_CURRENT_BINARY_DIR}/EmbeddedShaders.cpp)
string(REPLACE ";" "|" GLSL_LIST "${GLSL_FILES}")
add_custom_command(OUTPUT ${EMBEDDED}
  COMMAND ${CMAKE_COMMAND} -DOUT=${EMBEDDED} "-DFILES=${GLSL_LIST}"
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${GLSL_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding GLSL sources" VERBATIM)
add_library(cardio_shaders STATIC ${EMBEDDED})
