# One INTERFACE target carries the compiler policy; every gsx target links it.
add_library(gsx_compiler_policy INTERFACE)
target_compile_features(gsx_compiler_policy INTERFACE cxx_std_20)
target_compile_options(gsx_compiler_policy INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wconversion -Wno-sign-conversion)
if(GSX_WERROR)
  target_compile_options(gsx_compiler_policy INTERFACE -Werror)
endif()
if(GSX_NATIVE)
  # The same binary gives the same bits; -march=native only changes which binary that is.
  target_compile_options(gsx_compiler_policy INTERFACE -march=native)
endif()
if(GSX_SANITIZE)
  target_compile_options(gsx_compiler_policy INTERFACE -fsanitize=address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(gsx_compiler_policy INTERFACE -fsanitize=address,undefined)
endif()
if(GSX_FUZZ)
  # Coverage for libFuzzer in every gsx library, with the sanitizers that turn a bad read into a
  # finding; the fuzz targets link the fuzzer's main (fuzz/CMakeLists.txt).
  target_compile_options(gsx_compiler_policy INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(gsx_compiler_policy INTERFACE -fsanitize=address,undefined)
endif()
