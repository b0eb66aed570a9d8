# Google Benchmark programs, one per subject; results in docs/PERFORMANCE.md.
find_package(benchmark REQUIRED)
file(GLOB MARIONETTE_BENCHES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_bench.cpp)
# The GPU benchmark needs the app's renderer (and a display); the others only the core.
list(REMOVE_ITEM MARIONETTE_BENCHES ${CMAKE_CURRENT_SOURCE_DIR}/gpu_skinning_bench.cpp)
foreach(src ${MARIONETTE_BENCHES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE marionette_core benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${MARIONETTE_WARNINGS})
endforeach()
# The skinning benchmark skins the generated dense rig of the tests (tests/support/dense_rig.h).
target_sources(skinning_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/dense_rig.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp ${PROJECT_SOURCE_DIR}/tests/support/float_contract.cpp)
target_include_directories(skinning_bench PRIVATE ${PROJECT_SOURCE_DIR})
# The thread benchmark skins and evaluates the generated dense rig too.
target_sources(threads_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/dense_rig.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp)
# The FK benchmark measures the float kernel by the tests' contract (tests/support/float_contract.h).
target_sources(forward_kinematics_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/float_contract.cpp)
target_include_directories(forward_kinematics_bench PRIVATE ${PROJECT_SOURCE_DIR})
# The IK benchmark's generated chain is the tests' (tests/support/rig_builders.h).
target_sources(ik_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp)
target_include_directories(ik_bench PRIVATE ${PROJECT_SOURCE_DIR})

if(TARGET marionette_app_lib)
  add_executable(gpu_skinning_bench gpu_skinning_bench.cpp headless_egl_context.cpp
    ${PROJECT_SOURCE_DIR}/tests/support/dense_rig.cpp ${PROJECT_SOURCE_DIR}/tests/support/rig_builders.cpp)
  target_link_libraries(gpu_skinning_bench PRIVATE marionette_app_lib marionette_glad_egl
    benchmark::benchmark)
  target_include_directories(gpu_skinning_bench PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(gpu_skinning_bench PRIVATE ${MARIONETTE_WARNINGS})
endif()
