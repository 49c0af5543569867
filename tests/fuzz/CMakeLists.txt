# libFuzzer targets (EYETOOTH_FUZZ=ON, clang): the text a user hands eyetooth, fed to the
# GL-free core only. scripts/fuzz.sh builds them in build-san/ and runs them on corpus/.
foreach(target preset set)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE eyetooth_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
