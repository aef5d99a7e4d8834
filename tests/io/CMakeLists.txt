# io_tests: the shared text formats, one file per unit of src/io
wearlab_add_test_suite(io_tests SOURCES csv_test.cc LIBS wearlab_io)
