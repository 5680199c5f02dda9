cmake_minimum_required(VERSION 3.10)
project(free_azimuth_ins)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
add_compile_options(-Wall -Wextra)

find_package(catkin REQUIRED)
find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)

catkin_package(
  INCLUDE_DIRS include
  LIBRARIES free_azimuth_ins_core free_azimuth_ins_config
  DEPENDS EIGEN3
)

# ---------------------------------------------------------------------------------------------
# The physics library: Eigen only, no ROS.
add_library(free_azimuth_ins_core
  src/lib/rotation.cpp
  src/lib/earth.cpp
  src/lib/route.cpp
  src/lib/leg_route.cpp
  src/lib/vehicle_motion.cpp
  src/lib/gimbals.cpp
  src/lib/gyro_platform.cpp
  src/lib/pendulums.cpp
  src/lib/correction_integrators.cpp
  src/lib/navigation_computer.cpp
  src/lib/error_monitor.cpp
  src/lib/sampled_route.cpp
  src/lib/scenario.cpp
  src/lib/closed_loop.cpp
  src/lib/reference_model.cpp
  src/lib/meridian_scheme.cpp
  src/lib/perturbation_model.cpp
  src/lib/frequency_fit.cpp
)
target_include_directories(free_azimuth_ins_core PUBLIC include ${EIGEN3_INCLUDE_DIR})
set_target_properties(free_azimuth_ins_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# Scenario files, results and the batch run (adds yaml-cpp; still no ROS).
add_library(free_azimuth_ins_config
  src/lib/yaml_reader.cpp
  src/lib/scenario_yaml.cpp
  src/lib/results.cpp
  src/lib/batch_run.cpp
)
target_link_libraries(free_azimuth_ins_config PUBLIC free_azimuth_ins_core yaml-cpp)
set_target_properties(free_azimuth_ins_config PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(simulate src/tools/simulate_main.cpp)
target_link_libraries(simulate free_azimuth_ins_config)

# ---------------------------------------------------------------------------------------------
# Benchmarks (print figures; not part of the test run).
add_executable(benchmark_loop test/benchmarks/benchmark_loop.cpp)
target_link_libraries(benchmark_loop free_azimuth_ins_config)

# ---------------------------------------------------------------------------------------------
# Tests: gtests of the library without a roscore.
if(CATKIN_ENABLE_TESTING)
  set(FAI_GTESTS
    test_math
    test_leg_route
    test_sampled_route
    test_plant
    test_pendulums
    test_ideal_scheme
    test_navigation_forms
    test_exact_pendulum
    test_discretisation
    test_chapter3_loop
    test_meridian_scheme
    test_perturbation_model
    test_frequency_fit
    test_scenario_yaml
  )
  # Python unit tests (URDF, report tool), with JUnit results for catkin_test_results.
  foreach(t test_urdf test_report)
    catkin_run_tests_target(pyunit ${t} pyunit-${t}.xml
      COMMAND "/usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/test/${t}.py --junit-xml ${CATKIN_TEST_RESULTS_DIR}/${PROJECT_NAME}/pyunit-${t}.xml"
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endforeach()
  foreach(t ${FAI_GTESTS})
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test/${t}.cpp)
      catkin_add_gtest(${t} test/${t}.cpp WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
      target_link_libraries(${t} free_azimuth_ins_config gtest_main)
      target_include_directories(${t} PRIVATE test)
    endif()
  endforeach()
endif()
