find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

set(TEST_DEFS
  RIGSTUDIO_SHARED_ASSETS="${RIGSTUDIO_SHARED_DIR}/assets"
  RIGSTUDIO_BINARY="$<TARGET_FILE:rigstudio>")

# Unit tests of core, one file per module.
file(GLOB CORE_TESTS CONFIGURE_DEPENDS core/*.cpp)
add_executable(core_tests ${CORE_TESTS} support/test_support.cpp)
target_compile_definitions(core_tests PRIVATE ${TEST_DEFS})
target_include_directories(core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(core_tests PRIVATE rs_core GTest::gtest_main)
add_test(NAME core COMMAND core_tests)

# GL tests: the real binary renders off-screen under Xvfb; pixels are checked.
file(GLOB GL_TESTS CONFIGURE_DEPENDS gl/*.cpp)
add_executable(gl_tests ${GL_TESTS} support/test_support.cpp)
target_compile_definitions(gl_tests PRIVATE ${TEST_DEFS})
target_include_directories(gl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gl_tests PRIVATE rs_render GTest::gtest_main)
add_dependencies(gl_tests rigstudio)
add_test(NAME gl COMMAND gl_tests)

# End-to-end tests of the command line and GUI tests driving the window with xdotool.
file(GLOB E2E_TESTS CONFIGURE_DEPENDS e2e/*.cpp gui/*.cpp)
add_executable(e2e_tests ${E2E_TESTS} support/test_support.cpp support/app_process.cpp)
target_compile_definitions(e2e_tests PRIVATE ${TEST_DEFS})
target_include_directories(e2e_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(e2e_tests PRIVATE rs_render GTest::gtest_main)
add_dependencies(e2e_tests rigstudio)
add_test(NAME e2e COMMAND e2e_tests)

# Benchmarks (Google Benchmark), one program per file.
file(GLOB BENCHES CONFIGURE_DEPENDS bench/*.cpp)
foreach(b ${BENCHES})
  get_filename_component(name ${b} NAME_WE)
  add_executable(${name} ${b})
  target_compile_definitions(${name} PRIVATE ${TEST_DEFS})
  target_link_libraries(${name} PRIVATE rs_core benchmark::benchmark_main)
endforeach()

# Editor logic (undo, picking, dragging, saving) without a window.
file(GLOB UI_TESTS CONFIGURE_DEPENDS ui/*.cpp)
add_executable(ui_tests ${UI_TESTS} support/test_support.cpp)
target_compile_definitions(ui_tests PRIVATE ${TEST_DEFS})
target_include_directories(ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ui_tests PRIVATE rs_ui GTest::gtest_main)
add_test(NAME ui COMMAND ui_tests)
