# Compile options shared by every hdmm target (added per target, never globally).
add_library(hdmm_options INTERFACE)
target_compile_features(hdmm_options INTERFACE cxx_std_20)
target_compile_options(hdmm_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wno-deprecated-copy
  # The SIMD lanes (scalar/lanes.hpp) are passed to inline functions only: the psABI note on
  # wide vector arguments does not apply. No errno from sqrt, so that it vectorises.
  -Wno-psabi -fno-math-errno
  $<$<CONFIG:Release>:-O3>)

# HDMM_NATIVE: instructions for the building machine (AVX2, AVX-512, FMA where it has them),
# which the payload lanes of the sweep use; off for a binary meant for other machines.
# gcc 12 reports -Warray-bounds and -Wmaybe-uninitialized inside Eigen's AVX-512 packet code
# for small fixed-capacity matrices, on paths the run-time sizes never take (the sanitizer
# build, which is native too, checks the accesses themselves).
if(HDMM_NATIVE)
  target_compile_options(hdmm_options INTERFACE -march=native
    $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds -Wno-maybe-uninitialized>)
endif()

# HDMM_SANITIZE: AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer on every
# target linking hdmm_options; any report aborts (no recovery). scripts/sanitize.sh uses it.
if(HDMM_SANITIZE)
  set(hdmm_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=all)
  target_compile_options(hdmm_options INTERFACE ${hdmm_sanitizers} -fno-omit-frame-pointer)
  target_link_options(hdmm_options INTERFACE ${hdmm_sanitizers})
endif()

# HDMM_FUZZ (clang only): coverage instrumentation for libFuzzer plus ASan and UBSan on every
# target; the fuzz targets themselves link the libFuzzer driver (fuzz/CMakeLists.txt).
if(HDMM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "HDMM_FUZZ needs clang (libFuzzer), got ${CMAKE_CXX_COMPILER_ID}: "
                        "configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  target_compile_options(hdmm_options INTERFACE
    -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g)
  target_link_options(hdmm_options INTERFACE -fsanitize=address,undefined)
endif()
