# Shared command-line code (argument parsing, command registry, config checks) is a library
# so tests can use it; the executable is main.cpp plus one file per subcommand.
file(GLOB_RECURSE common_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/Common/*.cpp)
add_library(cuefusion_app_common STATIC ${common_sources})
target_link_libraries(cuefusion_app_common PUBLIC cuefusion_all)

file(GLOB_RECURSE app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cuefusion/*.cpp)
add_executable(cuefusion ${app_sources})
target_link_libraries(cuefusion PRIVATE "$<LINK_LIBRARY:WHOLE_ARCHIVE,cuefusion_app_common>")
