# the analysis scripts in bench/ (standard library only), each against a constructed case:
# bench/SCRIPT.py is driven by tests/bench/SCRIPT_test.py; further arguments go to the driver
function(add_bench_script_test name script)
  add_test(NAME BenchScripts.${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script}_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/${script} ${ARGN})
endfunction()

if(EXISTS /usr/bin/python3)
  add_bench_script_test(DiagonalTippingMeasuresAConstructedTrace diagonal_tipping)
  add_bench_script_test(TraceSlipSumsAConstructedTrace trace_slip)
  add_bench_script_test(TipBudgetClosesOnAConstructedTrace tip_budget)
  add_bench_script_test(StanceSinkSplitsAConstructedTrace stance_sink)
  add_bench_script_test(JointLagReadsTraceAndTelemetryAlike joint_lag)
  add_bench_script_test(GripBudgetSumsAConstructedTrace grip_budget)
  add_bench_script_test(RunswiftNormalWalkWritesTheShippedLogs runswift_normalwalk)
  add_bench_script_test(SpeedShapeFitsAConstructedValidation speed_shape)
  add_bench_script_test(StudyEnvelopePlacesAConstructedStudy study_envelope
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(StrideSweepWalksTheLoggedGaitAtItsOwnStride stride_sweep
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(PlausibilityBandCountsTouchdownsAsTheTrialDoes plausibility_band
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(MotorBandDerivesTheTablesMotorAndReadsTheTrialsRatio motor_band
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(TimeStepWalksEachStepAsTheTrialDoes time_step
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(StudyBandRunsTheSpecOnEachVariantOfTheRobot study_band
    --wearlab $<TARGET_FILE:wearlab>)
  add_bench_script_test(LifeBandWalksEachValueAsWearlabLifeDoes life_band
    --wearlab $<TARGET_FILE:wearlab>)
endif()
