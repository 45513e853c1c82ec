cmake_minimum_required(VERSION 3.25)
project(cuefusion VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(CUEFUSION_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CUEFUSION_BUILD_BENCH "Build the Google Benchmark programs" ON)

find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs features2d flann)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(box2d 2.4 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)

# LCM ships no CMake config on Debian; find it by hand.
find_path(LCM_INCLUDE_DIR lcm/lcm-cpp.hpp REQUIRED)
find_library(LCM_LIBRARY lcm REQUIRED)
find_program(LCM_GEN lcm-gen REQUIRED)
add_library(lcm::lcm UNKNOWN IMPORTED)
set_target_properties(lcm::lcm PROPERTIES IMPORTED_LOCATION ${LCM_LIBRARY}
                                          INTERFACE_INCLUDE_DIRECTORIES ${LCM_INCLUDE_DIR})

# Common compile settings for every cuefusion target.
add_library(cuefusion_options INTERFACE)
target_compile_options(cuefusion_options INTERFACE -Wall -Wextra -Wpedantic -Werror)
# GCC 12 reports false -Wrestrict positives inside libstdc++'s std::string operator+ at -O2
# (GCC bug 105329); the warning says nothing about our code there.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  target_compile_options(cuefusion_options INTERFACE -Wno-restrict)
endif()
target_include_directories(cuefusion_options INTERFACE ${CMAKE_SOURCE_DIR})
target_compile_definitions(cuefusion_options INTERFACE
  CUEFUSION_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(cuefusion_options INTERFACE
  ${OpenCV_LIBS} Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json lcm::lcm Threads::Threads)
target_include_directories(cuefusion_options SYSTEM INTERFACE ${OpenCV_INCLUDE_DIRS})

# cuefusion_area(NAME DIR [DEPS ...]): a static library of every .cpp below DIR.
# Module libraries are linked whole (WHOLE_ARCHIVE) so self-registration survives linking.
function(cuefusion_area name dir)
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/${dir}/*.cpp)
  if(sources)
    add_library(${name} STATIC ${sources})
  else()
    add_library(${name} INTERFACE)
  endif()
  get_target_property(type ${name} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_link_libraries(${name} INTERFACE cuefusion_options ${ARGN})
  else()
    target_link_libraries(${name} PUBLIC cuefusion_options ${ARGN})
  endif()
endfunction()

cuefusion_area(cuefusion_framework Framework)
add_subdirectory(Messages)
cuefusion_area(cuefusion_sim2d Sim2D cuefusion_framework box2d::box2d)
cuefusion_area(cuefusion_perception Modules/Perception cuefusion_framework)
cuefusion_area(cuefusion_sensing Modules/Sensing cuefusion_framework)
cuefusion_area(cuefusion_modeling Modules/Modeling cuefusion_framework)
cuefusion_area(cuefusion_motion Modules/Motion cuefusion_framework)
cuefusion_area(cuefusion_infrastructure Modules/Infrastructure cuefusion_framework cuefusion_sim2d)
cuefusion_area(cuefusion_behavior Behavior cuefusion_framework)

# Everything a robot and the simulator need, with module registrations kept.
add_library(cuefusion_all INTERFACE)
foreach(lib cuefusion_perception cuefusion_sensing cuefusion_modeling cuefusion_motion
            cuefusion_infrastructure cuefusion_behavior)
  get_target_property(type ${lib} TYPE)
  if(type STREQUAL "STATIC_LIBRARY")
    target_link_libraries(cuefusion_all INTERFACE "$<LINK_LIBRARY:WHOLE_ARCHIVE,${lib}>")
  else()
    target_link_libraries(cuefusion_all INTERFACE ${lib})
  endif()
endforeach()
target_link_libraries(cuefusion_all INTERFACE cuefusion_messages cuefusion_sim2d cuefusion_framework)

add_subdirectory(Apps)
if(CUEFUSION_BUILD_TESTS)
  enable_testing()
  add_subdirectory(Tests)
endif()
if(CUEFUSION_BUILD_BENCH)
  add_subdirectory(Bench)
endif()
