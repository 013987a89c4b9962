cmake_minimum_required(VERSION 3.25)
project(RigStudio VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# -DRIGSTUDIO_SANITIZE=ON: AddressSanitizer and UndefinedBehaviorSanitizer everywhere, halting on
# the first report (scripts/test.sh builds this in build-asan for the core, fuzz and CLI tests).
option(RIGSTUDIO_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(RIGSTUDIO_SANITIZE)
  # -O1 -g1: a quicker build that still gives sanitizer reports with file and line.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g1)
  add_link_options(-fsanitize=address,undefined)
endif()
# Rebuilds from another checkout of the same sources are cache hits where ccache is installed.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Every dependency is a Debian package (see scripts/setup.sh); nothing is downloaded.
find_package(glm REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(OpenGL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# Where the app finds its templates and bundled samples when run from the build tree.
set(RIGSTUDIO_ASSET_DIR "${CMAKE_SOURCE_DIR}/assets")
set(RIGSTUDIO_SHARED_DIR "${CMAKE_SOURCE_DIR}/../shared")

# ---- core: the rigging system, no GL, no GUI --------------------------------------------
file(GLOB_RECURSE CORE_SOURCES CONFIGURE_DEPENDS core/*.cpp)
# The per-frame path (rig evaluation, its solvers) is built fully optimised in every build type.
set_source_files_properties(core/rig/evaluate.cpp core/rig/spline_ik.cpp core/rig/rotation.cpp core/rig/two_bone_ik.cpp
  core/rig/driven_curve.cpp core/skin/skinning.cpp PROPERTIES COMPILE_OPTIONS "-O3")
add_library(rs_core STATIC ${CORE_SOURCES})
target_include_directories(rs_core PUBLIC ${CMAKE_SOURCE_DIR} /usr/include/stb)
target_compile_definitions(rs_core PUBLIC
  RIGSTUDIO_VERSION="${PROJECT_VERSION}"
  RIGSTUDIO_ASSET_DIR="${RIGSTUDIO_ASSET_DIR}")
target_link_libraries(rs_core PUBLIC glm::glm OpenMeshCore OpenMeshTools Eigen3::Eigen
  tinygltf nlohmann_json::nlohmann_json Threads::Threads stb)

# ---- shaders are compiled into the binary so it runs from anywhere ----------------------
file(GLOB SHADER_FILES CONFIGURE_DEPENDS shaders/*.glsl)
set(SHADER_HEADER ${CMAKE_BINARY_DIR}/generated/shader_sources.h)
add_custom_command(OUTPUT ${SHADER_HEADER}
  COMMAND ${CMAKE_COMMAND} -DOUT=${SHADER_HEADER} -DIN_DIR=${CMAKE_SOURCE_DIR}/shaders
          -P ${CMAKE_SOURCE_DIR}/shaders/embed_shaders.cmake
  DEPENDS ${SHADER_FILES} ${CMAKE_SOURCE_DIR}/shaders/embed_shaders.cmake)

# ---- render: OpenGL 3.3 core drawing of what core holds ---------------------------------
file(GLOB_RECURSE RENDER_SOURCES CONFIGURE_DEPENDS render/*.cpp)
add_library(rs_render STATIC ${RENDER_SOURCES} ${SHADER_HEADER})
target_include_directories(rs_render PUBLIC ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(rs_render PUBLIC rs_core OpenGL::GL glfw)

# ---- ui: Dear ImGui panels and viewport interaction -------------------------------------
file(GLOB_RECURSE UI_SOURCES CONFIGURE_DEPENDS ui/*.cpp)
add_library(rs_ui STATIC ${UI_SOURCES})
target_link_libraries(rs_ui PUBLIC rs_render PkgConfig::IMGUI)

# ---- app ---------------------------------------------------------------------------------
file(GLOB APP_SOURCES CONFIGURE_DEPENDS app/*.cpp)
add_executable(rigstudio ${APP_SOURCES})
target_link_libraries(rigstudio PRIVATE rs_ui)

# ---- tests ---------------------------------------------------------------------------------
option(RIGSTUDIO_TESTS "Build tests and benchmarks" ON)
if(RIGSTUDIO_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
