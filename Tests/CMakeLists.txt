find_package(GTest REQUIRED)
include(GoogleTest)

# cuefusion_test(NAME DIR LIBS...): one GoogleTest executable of every .cpp in Tests/DIR.
function(cuefusion_test name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources} ${CMAKE_CURRENT_SOURCE_DIR}/TestMain.cpp)
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gmock)
  target_compile_definitions(${name} PRIVATE
    CUEFUSION_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}")
  set(labels unit)
  if(dir STREQUAL "Scenarios")
    set(labels scenario)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "${labels}"
                       DISCOVERY_TIMEOUT 60)
endfunction()


cuefusion_test(test_framework Framework cuefusion_framework)
cuefusion_test(test_config Config "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_app_common>")
cuefusion_test(test_apps Apps "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_app_common>")
cuefusion_test(test_sim2d Sim2D cuefusion_all)
cuefusion_test(test_perception Perception "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_perception>" cuefusion_sim2d)
cuefusion_test(test_sensing Sensing "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_sensing>")
cuefusion_test(test_modeling Modeling "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_modeling>")
cuefusion_test(test_motion Motion "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_motion>")
cuefusion_test(test_behavior Behavior cuefusion_behavior)
cuefusion_test(test_infrastructure Infrastructure cuefusion_all)
cuefusion_test(test_messages Messages cuefusion_messages)
cuefusion_test(test_resources Resources cuefusion_all)
cuefusion_test(test_scenarios Scenarios "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_app_common>")

# Tests that run the command-line executable need it built first.
if(TARGET test_config)
  add_dependencies(test_config cuefusion)
endif()
if(TARGET test_messages)
  add_dependencies(test_messages cuefusion)
endif()
if(TARGET test_apps)
  add_dependencies(test_apps cuefusion)
endif()
if(TARGET test_scenarios)
  add_dependencies(test_scenarios cuefusion)
endif()

# This file decodes generated messages directly: see Messages/CMakeLists.txt.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/Messages/MessagesTest.cpp
  PROPERTIES COMPILE_OPTIONS "-Wno-maybe-uninitialized")
