# floatenv's MuJoCo engine plugin (floatenv.hydrodynamics), built on install by
# scikit-build-core (pyproject.toml) against the headers and library of the mujoco wheel.
cmake_minimum_required(VERSION 3.18)
project(floatenv_native LANGUAGES NONE)

include(CheckLanguage)
check_language(CXX)
if(NOT CMAKE_CXX_COMPILER)
  message(FATAL_ERROR "floatenv: no C++ compiler found. floatenv builds a native MuJoCo plugin "
                      "on install and needs a C++17 compiler (g++ >= 8 or clang++ >= 7) and "
                      "CMake >= 3.18: install them (Debian/Ubuntu: apt install g++ cmake) and "
                      "run pip install again.")
endif()
enable_language(CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# the mujoco package of the Python that builds us (its headers and libmujoco)
find_package(Python COMPONENTS Interpreter REQUIRED)
execute_process(
  COMMAND "${Python_EXECUTABLE}" -c
    "import importlib.util, os; print(os.path.dirname(importlib.util.find_spec('mujoco').origin))"
  OUTPUT_VARIABLE MUJOCO_DIR OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE found)
if(NOT found EQUAL 0 OR NOT EXISTS "${MUJOCO_DIR}/include/mujoco/mjplugin.h")
  message(FATAL_ERROR "floatenv: the mujoco Python package (with its C headers) is needed to "
                      "build the native plugin; pip installs it as a build requirement")
endif()
file(GLOB MUJOCO_LIBRARY "${MUJOCO_DIR}/libmujoco.so.*" "${MUJOCO_DIR}/libmujoco.*.dylib"
     "${MUJOCO_DIR}/mujoco.lib")
list(GET MUJOCO_LIBRARY 0 MUJOCO_LIBRARY)
message(STATUS "floatenv: building against ${MUJOCO_DIR}")

file(GLOB SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cc")
add_library(floatenv_hydro SHARED ${SOURCES})
target_include_directories(floatenv_hydro PRIVATE "${MUJOCO_DIR}/include")
target_link_libraries(floatenv_hydro PRIVATE "${MUJOCO_LIBRARY}")
# -fopenmp-simd: `#pragma omp simd` vectorises the wave sums (no OpenMP runtime is used)
target_compile_options(floatenv_hydro PRIVATE -O2 -fopenmp-simd -Wall -Wextra
                       -Wno-unused-parameter)
# the block history repeats floatenv/simulation.py's arithmetic operation by operation (bit for
# bit): no fused multiply-adds there
set_source_files_properties(src/history.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
set_target_properties(floatenv_hydro PROPERTIES PREFIX "lib" OUTPUT_NAME floatenv_hydro)

install(TARGETS floatenv_hydro LIBRARY DESTINATION floatenv/native RUNTIME DESTINATION floatenv/native)
