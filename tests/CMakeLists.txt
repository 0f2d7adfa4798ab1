include(GoogleTest)
# One executable per pipeline stage; core, ecg and gui suites run without a display, render
# and app suites need an X display (Xvfb in CI, see scripts/setup.sh).
function(cardio_test_suite name)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(test_${name} ${sources})
  target_link_libraries(test_${name} PRIVATE ${ARGN} GTest::gtest_main)
  target_include_directories(test_${name} PRIVATE ${CMAKE_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(test_${name} PRIVATE
    CARDIO4D_SAMPLE_DIR="${CARDIO4D_SAMPLE_DIR}"
    CARDIO4D_BINARY="$<TARGET_FILE:cardio4d>"
    CARDIO4D_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  gtest_discover_tests(test_${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${name})
endfunction()

cardio_test_suite(core cardio_core)
cardio_test_suite(ecg cardio_ecg)
cardio_test_suite(io cardio_io)
cardio_test_suite(render cardio_render)
cardio_test_suite(bench cardio_bench)
cardio_test_suite(app cardio_io)
if(CARDIO4D_BUILD_GUI)
  cardio_test_suite(gui cardio_gui cardio_io)  # the window's logic that needs no window
endif()
# The app suite and the render command tests run the cardio4d binary itself.
add_dependencies(test_app cardio4d)
add_dependencies(test_render cardio4d)
