# the trace analyses in bench/ (standard library only), each against a constructed trace
if(EXISTS /usr/bin/python3)
  add_test(NAME BenchScripts.DiagonalTippingMeasuresAConstructedTrace
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/diagonal_tipping_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/diagonal_tipping)
  add_test(NAME BenchScripts.TraceSlipSumsAConstructedTrace
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/trace_slip_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/trace_slip)
  add_test(NAME BenchScripts.TipBudgetClosesOnAConstructedTrace
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/tip_budget_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/tip_budget)
  add_test(NAME BenchScripts.StanceSinkSplitsAConstructedTrace
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/stance_sink_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/stance_sink)
  add_test(NAME BenchScripts.JointLagReadsTraceAndTelemetryAlike
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/joint_lag_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp/joint_lag)
endif()
