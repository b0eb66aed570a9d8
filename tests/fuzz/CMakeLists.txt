# libFuzzer harnesses of the file readers (MARIONETTE_FUZZ=ON, clang only; meant to be combined
# with MARIONETTE_SANITIZE=ON). tests/fuzz/<name>_fuzzer.cpp becomes the executable fuzz_<name>,
# with its dictionary <name>.dict and seeds corpus/<name>/; fuzz_all builds them all.
# scripts/fuzz.sh builds and runs them.
set(MARIONETTE_FUZZERS ply dmat pose bvh seed_rig keyframe gltf glb)

add_library(marionette_fuzz_fixtures STATIC fuzz_fixtures.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp ${PROJECT_SOURCE_DIR}/tests/support/gltf_scenes.cpp)
target_include_directories(marionette_fuzz_fixtures PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(marionette_fuzz_fixtures PUBLIC marionette_core)
target_compile_options(marionette_fuzz_fixtures PRIVATE ${MARIONETTE_WARNINGS})

add_custom_target(fuzz_all)
foreach(name IN LISTS MARIONETTE_FUZZERS)
  add_executable(fuzz_${name} ${name}_fuzzer.cpp)
  target_link_libraries(fuzz_${name} PRIVATE marionette_fuzz_fixtures)
  target_compile_options(fuzz_${name} PRIVATE ${MARIONETTE_WARNINGS} -fsanitize=fuzzer)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  add_dependencies(fuzz_all fuzz_${name})
endforeach()

# Writes the generated seeds (the project's own writers on small rigs) into corpus/<name>/.
add_executable(fuzz_make_seeds make_fuzz_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE marionette_fuzz_fixtures)
target_compile_options(fuzz_make_seeds PRIVATE ${MARIONETTE_WARNINGS})
add_dependencies(fuzz_all fuzz_make_seeds)
