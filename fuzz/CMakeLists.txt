# The libFuzzer targets (make fuzz): built with clang when REPOSE_FUZZ is on, the library
# compiled with -fsanitize=fuzzer-no-link,address,undefined by the top-level CMakeLists.txt.
foreach(name scenario stl particle_table photo)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE repose_lib)
  target_include_directories(fuzz_${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
