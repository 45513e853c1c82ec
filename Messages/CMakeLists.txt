# LCM message types: every Messages/*.lcm declares one struct of package cuefusion_msgs whose
# name is the file's name; lcm-gen turns it into <cuefusion_msgs/NAME.hpp> at build time.
file(GLOB lcm_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.lcm)
set(out_dir ${CMAKE_BINARY_DIR}/generated)
set(headers)
foreach(lcm_file ${lcm_files})
  get_filename_component(type ${lcm_file} NAME_WE)
  set(header ${out_dir}/cuefusion_msgs/${type}.hpp)
  list(APPEND headers ${header})
  add_custom_command(OUTPUT ${header}
    COMMAND ${LCM_GEN} --cpp --cpp-std c++11 --cpp-hpath ${out_dir} ${lcm_file}
    DEPENDS ${lcm_file}
    COMMENT "lcm-gen ${type}")
endforeach()
add_custom_target(cuefusion_messages_gen DEPENDS ${headers})

# Converters between representations and messages, and the cycle log.
file(GLOB_RECURSE converter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(cuefusion_messages STATIC ${converter_sources})
add_dependencies(cuefusion_messages cuefusion_messages_gen)
target_include_directories(cuefusion_messages SYSTEM PUBLIC ${out_dir})
target_link_libraries(cuefusion_messages PUBLIC cuefusion_framework lcm::lcm)
# lcm-gen's decode() reads the hash through an out-parameter; GCC 12 at -O2 cannot see it is
# set before use (a false maybe-uninitialized in generated code).
target_compile_options(cuefusion_messages PRIVATE -Wno-maybe-uninitialized)
