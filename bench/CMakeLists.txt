# Google Benchmark programs, one per subject; results in docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
file(GLOB MARIONETTE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
foreach(src ${MARIONETTE_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE marionette_core benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${MARIONETTE_WARNINGS})
endforeach()
# The skinning benchmark skins the generated dense rig of the tests (tests/support/dense_rig.h).
target_sources(skinning_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/dense_rig.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp)
target_include_directories(skinning_bench PRIVATE ${PROJECT_SOURCE_DIR})
