cmake_minimum_required(VERSION 3.25)
project(brisa VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The Python module links the static libraries: build them position
# independent, without semantic interposition (keeps same-TU inlining).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# AVX2 + FMA when the build machine has them (every x86-64 server of the
# last decade); never -march=native, so binaries move between machines of
# one kind. FMA contraction is on: results are bit-identical run to run and
# across thread counts for one binary (docs/performance.md).
option(BRISA_AVX2 "Compile with -mavx2 -mfma (auto-detected)" ON)
if(BRISA_AVX2 AND EXISTS /proc/cpuinfo)
  file(READ /proc/cpuinfo _cpuinfo)
  if(NOT _cpuinfo MATCHES "avx2" OR NOT _cpuinfo MATCHES "fma")
    set(BRISA_AVX2 OFF)
  endif()
endif()

add_compile_options(-Wall -Wextra -Wpedantic -fno-semantic-interposition)
if(BRISA_AVX2)
  add_compile_options(-mavx2 -mfma -ffp-contract=fast)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
list(APPEND CMAKE_MODULE_PATH /usr/share/cmake/geographiclib)
find_package(GeographicLib REQUIRED)

# Layers (ARCHITECTURE.md §1): core <- sim <- (rl <- agents) <- apps.
file(GLOB_RECURSE BRISA_CORE_SRC CONFIGURE_DEPENDS src/core/*.cc)
add_library(brisa_core STATIC ${BRISA_CORE_SRC})
target_include_directories(brisa_core PUBLIC src)
target_link_libraries(brisa_core PUBLIC Eigen3::Eigen)
target_compile_definitions(brisa_core PUBLIC BRISA_VERSION="${PROJECT_VERSION}")

file(GLOB_RECURSE BRISA_SIM_SRC CONFIGURE_DEPENDS src/sim/*.cc)
add_library(brisa_sim STATIC ${BRISA_SIM_SRC})
target_link_libraries(brisa_sim PUBLIC brisa_core PRIVATE yaml-cpp ${GeographicLib_LIBRARIES})
target_include_directories(brisa_sim PRIVATE ${GeographicLib_INCLUDE_DIRS})
target_compile_definitions(brisa_sim PUBLIC BRISA_DATA_DIR="${CMAKE_SOURCE_DIR}/data")
# The batched step computes one boat on doubles and four in Double4 lanes and
# must give the same bits both ways: no implicit FMA contraction (GCC fuses
# a*b + c*d on either side depending on the type); its FMAs are explicit.
set_source_files_properties(src/sim/physics/batch_step.cc PROPERTIES COMPILE_OPTIONS -ffp-contract=off)

file(GLOB_RECURSE BRISA_RL_SRC CONFIGURE_DEPENDS src/rl/*.cc)
add_library(brisa_rl STATIC ${BRISA_RL_SRC})
find_package(Threads REQUIRED)
target_link_libraries(brisa_rl PUBLIC brisa_sim Threads::Threads PRIVATE yaml-cpp)

file(GLOB_RECURSE BRISA_VALIDATION_SRC CONFIGURE_DEPENDS src/validation/*.cc)
add_library(brisa_validation STATIC ${BRISA_VALIDATION_SRC})
target_link_libraries(brisa_validation PUBLIC brisa_sim)

# agents/ without torch: the sailing PID, evaluation, the training envs,
# buffers, logs and presets.
file(GLOB BRISA_AGENTS_SRC CONFIGURE_DEPENDS src/agents/pid/*.cc src/agents/eval/*.cc src/agents/mission/*.cc src/agents/common/*.cc
     src/agents/io/*.cc)
add_library(brisa_agents STATIC ${BRISA_AGENTS_SRC})
target_link_libraries(brisa_agents PUBLIC brisa_rl PRIVATE yaml-cpp)

# agents/ on libtorch (ARCHITECTURE.md §8): networks, PPO, SAC, TorchScript.
# Few translation units: each including <torch/torch.h> costs ~20 s and ~1 GB.
find_package(Torch REQUIRED)
file(GLOB BRISA_LEARN_SRC CONFIGURE_DEPENDS src/agents/torch/*.cc src/agents/ppo/*.cc src/agents/sac/*.cc
     src/agents/train.cc)
add_library(brisa_learn STATIC ${BRISA_LEARN_SRC})
target_link_libraries(brisa_learn PUBLIC brisa_agents ${TORCH_LIBRARIES})

file(GLOB_RECURSE BRISA_CLI_SRC CONFIGURE_DEPENDS src/apps/cli/*.cc)
add_executable(brisa ${BRISA_CLI_SRC})
target_link_libraries(brisa PRIVATE brisa_learn brisa_validation nlohmann_json::nlohmann_json CLI11::CLI11)

# The sailing PID's measured figures of docs/agents.md (no libtorch).
add_executable(brisa_pid_experiments tools/pid_experiments/main.cc tools/pid_experiments/common.cc
  tools/pid_experiments/vmg.cc tools/pid_experiments/tack.cc tools/pid_experiments/sea_awa.cc
  tools/pid_experiments/rudder.cc tools/pid_experiments/sheet.cc)
target_link_libraries(brisa_pid_experiments PRIVATE brisa_agents CLI11::CLI11)

# The physics step's fastest-of-R time on the bench condition (docs/performance.md).
add_executable(brisa_step_timer tools/step_timer.cc)
target_link_libraries(brisa_step_timer PRIVATE brisa_sim CLI11::CLI11)

# Python module `brisa` (python/brisa/ + the compiled _brisa) in build/python/.
# Configure with -DPython3_EXECUTABLE=/usr/bin/python3 (the Makefile does).
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)  # Debian's, with numpy (not a pyenv shim)
endif()
find_package(Python3 COMPONENTS Interpreter Development)
find_package(pybind11 CONFIG QUIET)
set(BRISA_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
if(Python3_FOUND AND pybind11_FOUND)
  pybind11_add_module(_brisa src/apps/python/module.cc)
  target_link_libraries(_brisa PRIVATE brisa_rl)
  set_target_properties(_brisa PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${BRISA_PYTHON_DIR}/brisa)
  file(GLOB BRISA_PY_SRC CONFIGURE_DEPENDS python/brisa/*.py)
  add_custom_target(brisa_python_files ALL
    COMMAND ${CMAKE_COMMAND} -E make_directory ${BRISA_PYTHON_DIR}/brisa
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${BRISA_PY_SRC} ${BRISA_PYTHON_DIR}/brisa/
    COMMENT "Python package -> ${BRISA_PYTHON_DIR}/brisa")
  add_dependencies(_brisa brisa_python_files)
  target_compile_definitions(brisa PRIVATE BRISA_PYTHON_EXE="${Python3_EXECUTABLE}"
                                           BRISA_PYTHON_DIR="${BRISA_PYTHON_DIR}")
else()
  message(WARNING "pybind11 or Python3 development files not found: the Python module is not built")
endif()

enable_testing()
find_package(GTest REQUIRED)
file(GLOB_RECURSE BRISA_TEST_SRC CONFIGURE_DEPENDS tests/*_test.cc)
add_executable(brisa_tests ${BRISA_TEST_SRC})
target_link_libraries(brisa_tests PRIVATE brisa_learn brisa_validation nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(brisa_tests PRIVATE tests)
include(GoogleTest)
gtest_discover_tests(brisa_tests DISCOVERY_TIMEOUT 60)
# End-to-end tests of the CLI binary.
file(GLOB BRISA_CLI_TESTS CONFIGURE_DEPENDS tests/cli/*.sh)
foreach(t ${BRISA_CLI_TESTS})
  get_filename_component(n ${t} NAME_WE)
  add_test(NAME cli.${n} COMMAND bash ${t} $<TARGET_FILE:brisa> ${CMAKE_SOURCE_DIR})
endforeach()
add_test(NAME tools.pid_experiments
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/pid_experiments.sh $<TARGET_FILE:brisa_pid_experiments> ${CMAKE_SOURCE_DIR})
add_test(NAME tools.step_timer
  COMMAND bash ${CMAKE_SOURCE_DIR}/tests/tools/step_timer.sh $<TARGET_FILE:brisa_step_timer> ${CMAKE_SOURCE_DIR})

if(TARGET _brisa)
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT "PYTHONPATH=${BRISA_PYTHON_DIR};BRISA_CLI=$<TARGET_FILE:brisa>" TIMEOUT 600)
endif()

find_package(benchmark QUIET)
if(benchmark_FOUND)
  file(GLOB BRISA_BENCH_SRC CONFIGURE_DEPENDS bench/*_bench.cc)
  if(BRISA_BENCH_SRC)
    add_executable(brisa_bench ${BRISA_BENCH_SRC})
    target_link_libraries(brisa_bench PRIVATE brisa_rl benchmark::benchmark_main)
  endif()
endif()
