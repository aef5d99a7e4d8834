# libFuzzer targets (WEARLAB_FUZZ=ON with clang; scripts/fuzz.sh runs one, docs/hardening.md).
# Every target reads one input format; bad input may only throw std::invalid_argument.
set(wearlab_fuzz_targets
  fuzz_robot_model fuzz_mesh fuzz_study_spec fuzz_servo_table fuzz_gait_genes
  fuzz_simulator_params fuzz_lap_log fuzz_telemetry fuzz_journal fuzz_urbi_reply)
foreach(target ${wearlab_fuzz_targets})
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE wearlab_study wearlab_aibo wearlab_warnings)
  target_compile_definitions(${target} PRIVATE WEARLAB_DATA_DIR="${WEARLAB_DATA_DIR}")
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
add_custom_target(fuzz_all DEPENDS ${wearlab_fuzz_targets})
