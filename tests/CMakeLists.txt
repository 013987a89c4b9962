find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)

set(TEST_DEFS
  RIGSTUDIO_SHARED_ASSETS="${RIGSTUDIO_SHARED_DIR}/assets"
  RIGSTUDIO_BINARY="$<TARGET_FILE:rigstudio>")

# One GoogleTest program per folder of tests, registered with CTest as NAME.
# rs_test(NAME LIBRARY GLOBS... [NEEDS_APP] [SUPPORT extra.cpp...])
function(rs_test name library)
  cmake_parse_arguments(ARG "NEEDS_APP" "" "GLOBS;SUPPORT" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${ARG_GLOBS})
  add_executable(${name}_tests ${sources} support/test_support.cpp ${ARG_SUPPORT})
  target_compile_definitions(${name}_tests PRIVATE ${TEST_DEFS})
  target_include_directories(${name}_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name}_tests PRIVATE ${library} GTest::gtest_main)
  if(ARG_NEEDS_APP)
    add_dependencies(${name}_tests rigstudio)  # these tests run the real binary
  endif()
  add_test(NAME ${name} COMMAND ${name}_tests)
endfunction()

# Unit tests of core, one file per module.
rs_test(core rs_core GLOBS core/*.cpp SUPPORT support/weight_meshes.cpp support/weight_references.cpp support/blender_heat.cpp)
# The document (what the editor edits: undo, saving, the rig, posing, the pose library, the
# background weights, the export, revisions) with no display: it links rs_core only.
rs_test(document rs_core GLOBS document/*.cpp SUPPORT support/document_support.cpp)
# The view over it: picking and dragging widgets and controls, the manipulators, the picker
# layout, and the export window drawn headless with ImGui.
rs_test(ui rs_ui GLOBS ui/*.cpp)
# GL tests under Xvfb: the real binary or the renderer in-process draws off-screen; pixels are checked.
rs_test(gl rs_ui GLOBS gl/*.cpp NEEDS_APP)
# End-to-end tests of the command line and GUI tests driving the window with xdotool.
rs_test(e2e rs_render GLOBS e2e/*.cpp gui/*.cpp NEEDS_APP SUPPORT support/app_process.cpp support/gui_session.cpp)

# The loaders under a deterministic mutation fuzzer (in-process, every input format), and the
# ../shared/fuzz/ regression files through the real binary.
rs_test(fuzz rs_core GLOBS fuzz/test_*.cpp NEEDS_APP SUPPORT fuzz/mutate.cpp fuzz/seed_corpus.cpp fuzz/fuzz_targets.cpp)

# Benchmarks (Google Benchmark), one program per file. They link rs_render (which brings
# rs_core) so that a benchmark can draw, as interactive_bench does under xvfb-run.
file(GLOB BENCHES CONFIGURE_DEPENDS bench/*.cpp)
foreach(b ${BENCHES})
  get_filename_component(name ${b} NAME_WE)
  add_executable(${name} ${b})
  target_compile_definitions(${name} PRIVATE ${TEST_DEFS})
  target_link_libraries(${name} PRIVATE rs_render benchmark::benchmark_main)
endforeach()

# The weights study (tests/study/weights_study.cpp): how core/skin/weight_params.h was chosen.
add_executable(weights_study study/weights_study.cpp support/weight_references.cpp support/blender_heat.cpp support/test_support.cpp)
target_compile_definitions(weights_study PRIVATE ${TEST_DEFS})
target_include_directories(weights_study PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(weights_study PRIVATE rs_core GTest::gtest)
