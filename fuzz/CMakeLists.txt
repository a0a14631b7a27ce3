# libFuzzer targets (docs/fuzzing.md): one per parser, and one for a model's
# whole way through the library. Added by SWEPT_FUZZ=ON with clang.
#
# The targets link their own copy of swept_core and swept_io, compiled here
# from the same sources with the fuzzer's coverage instrumentation and ASan
# and UBSan (-fsanitize=fuzzer-no-link,address,undefined), so that libFuzzer
# is guided by the branches of the parser, the curves and the sampling, and
# the rest of this build keeps its ordinary flags.
#
# With SWEPT_FUZZ_COVERAGE=ON the same targets are built with clang's
# source-based coverage instead of the sanitizers, to replay a corpus and
# measure which lines it reaches (scripts/fuzz.sh coverage).

option(SWEPT_FUZZ_COVERAGE "Build the fuzz targets with source-based coverage, not sanitizers, to replay a corpus" OFF)
if(SWEPT_FUZZ_COVERAGE)
  set(fuzz_library_flags -fprofile-instr-generate -fcoverage-mapping)
  set(fuzz_link_flags -fsanitize=fuzzer -fprofile-instr-generate -fcoverage-mapping)
else()
  set(fuzz_library_flags -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
  set(fuzz_link_flags -fsanitize=fuzzer,address,undefined)
endif()

# The library, instrumented: every source of swept_core and swept_io.
add_library(swept_fuzz_library STATIC ${swept_core_sources} ${swept_io_sources})
target_include_directories(swept_fuzz_library PUBLIC ${PROJECT_SOURCE_DIR}/include ${SWEPT_GENERATED_INCLUDE_DIR})
target_link_libraries(swept_fuzz_library PUBLIC glm::glm PkgConfig::GLU PRIVATE nlohmann_json::nlohmann_json
  PkgConfig::LIB3MF Threads::Threads PkgConfig::TINYXML2 PkgConfig::FONTS PkgConfig::HWY)
# The batch kernels as swept_core builds them: src/ for HWY_TARGET_INCLUDE,
# no FMA contraction (source properties are per folder, so set here too).
target_include_directories(swept_fuzz_library PRIVATE ${PROJECT_SOURCE_DIR}/src)
set_source_files_properties(${PROJECT_SOURCE_DIR}/src/curve/batch_simd.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
target_compile_features(swept_fuzz_library PUBLIC cxx_std_17)
target_compile_options(swept_fuzz_library PUBLIC -g ${fuzz_library_flags})

# What the targets share with the regression tests (tests/regressions/).
add_library(swept_fuzz_pipeline STATIC model_pipeline.cpp)
target_link_libraries(swept_fuzz_pipeline PUBLIC swept_fuzz_library)
target_include_directories(swept_fuzz_pipeline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
swept_target_warnings(swept_fuzz_library swept_fuzz_pipeline)

foreach(target fuzz_swp_parse fuzz_swp_build fuzz_svg_read)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE swept_fuzz_pipeline)
  target_link_options(${target} PRIVATE ${fuzz_link_flags})
  swept_target_warnings(${target})
endforeach()
