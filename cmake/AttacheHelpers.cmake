# Shared build settings for every Attaché target.

if(ATTACHE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Tests scale latency bounds by the sanitizers' slowdown; GCC defines __SANITIZE_ADDRESS__ but
  # clang 14 does not, so the build says it itself.
  add_compile_definitions(ATTACHE_SANITIZED=1)
  # Every CTest test of this build runs with LeakSanitizer's intercept_tls_get_addr=0, appended
  # to the caller's LSAN_OPTIONS. The sanitizer runtime's __tls_get_addr interceptor (LLVM
  # before 17, so clang 14; GCC's libasan up to 13) takes a dynamic TLS block that starts 16
  # bytes into a page for one of glibc <= 2.24 and reads its range from the two words before
  # it; with glibc 2.36 those are heap garbage, and the leak check's tracer scans them and dies
  # ("Tracer caught signal 11"). Seen with the dlopened libOSMesa/libLLVM: verbosity=2 logs
  # `tls={0x2231 0x1800001102}`; RenderCommand.WritesAnImageOfTheRequestedSize crashed 3 of 3
  # times, 0 of 3 with the flag. The blocks are still scanned, as the heap chunks they are
  # (docs/robustness.md, "Sanitizers").
  set(ATTACHE_SANITIZER_TEST_PROPERTIES
      ENVIRONMENT_MODIFICATION "LSAN_OPTIONS=string_append::intercept_tls_get_addr=0")
  # CTest timeouts are hang detectors, not product bounds: ASan + UBSan at -O1 runs the proximity
  # tests ~10x slower than Release, and MeshDistance.InterlockingHullsOverlapMeshesApart (7.9 s
  # of CPU in Release) ran into its 600 s at load 5.5 on the shared 2-core machine.
  set(ATTACHE_SANITIZER_TIMEOUT_FACTOR 3)
endif()

# Fuzzing: every library gets libFuzzer's coverage instrumentation plus ASan/UBSan; only the
# targets in tests/fuzz link the libFuzzer driver (ATTACHE_FUZZ_LINK_FLAGS). clang only.
if(ATTACHE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ATTACHE_FUZZ needs clang: -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  if(NOT ATTACHE_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(ATTACHE_FUZZ_LINK_FLAGS -fsanitize=fuzzer)
endif()

find_program(ATTACHE_CCACHE ccache)
if(ATTACHE_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${ATTACHE_CCACHE}")
  set(CMAKE_C_COMPILER_LAUNCHER "${ATTACHE_CCACHE}")
endif()

# attache_library(NAME SOURCES... [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# One library per module; headers live beside sources and are included from the repo root.
function(attache_library name)
  cmake_parse_arguments(ARG "SHARED" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  if(ARG_SHARED)
    add_library(${name} SHARED ${ARG_SOURCES})
  else()
    add_library(${name} STATIC ${ARG_SOURCES})
  endif()
  target_include_directories(${name} PUBLIC "${ATTACHE_SOURCE_ROOT}")
  target_compile_options(${name} PRIVATE -Wall -Wextra -Wno-unused-parameter)
  target_link_libraries(${name} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
endfunction()

# attache_test(NAME SOURCES... DEPS ... [LABELS ...] [TIMEOUT s])
function(attache_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT" "SOURCES;DEPS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main Threads::Threads)
  target_include_directories(${name} PRIVATE "${ATTACHE_SOURCE_ROOT}")
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  if(ATTACHE_SANITIZER_TIMEOUT_FACTOR)
    math(EXPR ARG_TIMEOUT "${ARG_TIMEOUT} * ${ATTACHE_SANITIZER_TIMEOUT_FACTOR}")
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${ATTACHE_SOURCE_ROOT}"
    DISCOVERY_TIMEOUT 60
    PROPERTIES TIMEOUT ${ARG_TIMEOUT} ${ATTACHE_SANITIZER_TEST_PROPERTIES})
  # Labels are set by a script CTest reads after the discovered tests: gtest_discover_tests
  # flattens PROPERTIES into key/value pairs, so a list of labels kept only the first one and
  # shifted every later pair (`ctest -L symbolic` found nothing).
  if(ARG_LABELS)
    set(labels_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
    file(WRITE "${labels_script}"
         "if(DEFINED ${name}_TESTS)\n"
         "  set_tests_properties(\${${name}_TESTS} PROPERTIES LABELS \"${ARG_LABELS}\")\n"
         "endif()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${labels_script}")
  endif()
endfunction()
