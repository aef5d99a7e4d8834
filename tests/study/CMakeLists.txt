wearlab_add_test_suite(study_tests
  SOURCES
    statistics_test.cc
    study_spec_test.cc
    output_files_test.cc
    study_report_test.cc
    journal_test.cc
    folder_lock_test.cc
    resume_provenance_test.cc
    study_runner_test.cc
    thesis_data_test.cc
    provenance_test.cc
    shell_command_test.cc
    learner_versus_random_test.cc
    shard_test.cc
    merge_test.cc
    mpi_runner_test.cc
  LIBS wearlab_study)
add_dependencies(study_tests wearlab)
# the journal tests read the committed journal of format version 1 (journal_v1.jsonl)
target_compile_definitions(study_tests PRIVATE WEARLAB_STUDY_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
# the MPI tests start mpirun (skipped, with a message, where MPI or mpirun is missing)
target_compile_definitions(study_tests PRIVATE WEARLAB_MPIEXEC="${MPIEXEC_EXECUTABLE}")

# studies/plot_study.py and studies/check_csv.py on a synthetic study folder; needs
# /usr/bin/python3 with matplotlib and pandas (the driver exits 77, a skip, without them)
set(study_python /usr/bin/python3)
if(EXISTS ${study_python})
  add_test(NAME StudyScripts.PlotAndCheckSyntheticStudy
    COMMAND ${study_python} ${CMAKE_CURRENT_SOURCE_DIR}/plot_study_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/plot_study)
  set_tests_properties(StudyScripts.PlotAndCheckSyntheticStudy PROPERTIES
    SKIP_RETURN_CODE 77 TIMEOUT 300 ENVIRONMENT "MPLBACKEND=Agg")
  # studies/results_tables.py: docs/results.md's tables are the ones its summary.csv gives
  add_test(NAME StudyScripts.ResultsTablesCarryTheCsvNumbers
    COMMAND ${study_python} ${CMAKE_CURRENT_SOURCE_DIR}/results_tables_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/results_tables)
endif()

# docs/results.md's tables are the ones docs/results/summary.csv gives
if(EXISTS ${study_python})
  add_test(NAME StudyScripts.ResultsMdMatchesItsSummary
    COMMAND ${study_python} ${PROJECT_SOURCE_DIR}/studies/results_tables.py
      ${PROJECT_SOURCE_DIR}/docs/results/summary.csv --check ${PROJECT_SOURCE_DIR}/docs/results.md)
  add_test(NAME StudyScripts.ResultsMdMatchesItsBaselinesSummary
    COMMAND ${study_python} ${PROJECT_SOURCE_DIR}/studies/results_tables.py
      ${PROJECT_SOURCE_DIR}/docs/results/baselines/summary.csv --check
      ${PROJECT_SOURCE_DIR}/docs/results.md --name baselines)
endif()

# scripts/kill_resume.py: a tiny study killed with SIGKILL at 5 seeded random moments and
# resumed each time ends with CSVs byte-identical to an uninterrupted run (~10 s CPU)
if(EXISTS ${study_python})
  add_test(NAME StudyScripts.KilledFiveTimesResumesByteIdentically
    COMMAND ${study_python} ${PROJECT_SOURCE_DIR}/scripts/kill_resume.py --wearlab $<TARGET_FILE:wearlab>
      --spec ${CMAKE_CURRENT_SOURCE_DIR}/kill_resume_tiny.toml --work ${CMAKE_CURRENT_BINARY_DIR}/tmp/kill_resume
      --kills 5 --seed 1)
  set_tests_properties(StudyScripts.KilledFiveTimesResumesByteIdentically PROPERTIES TIMEOUT 300)
endif()
