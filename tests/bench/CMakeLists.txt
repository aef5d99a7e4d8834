# bench/diagonal_tipping.py (standard library only): its measures of a constructed trace
if(EXISTS /usr/bin/python3)
  add_test(NAME BenchScripts.DiagonalTippingMeasuresAConstructedTrace
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/diagonal_tipping_test.py
      --source ${PROJECT_SOURCE_DIR} --tmp ${CMAKE_CURRENT_BINARY_DIR}/tmp)
endif()
