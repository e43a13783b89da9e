# Tests of app/input (issue 12 §1): the decoder and sources on fake time; the
# serial switch through a pseudo-terminal pair standing in for the radio module.
toolsight_test(NAME test_input_radio SOURCES test_radio_decoder.cpp LIBS toolsight_input)
toolsight_test(NAME test_input_sources SOURCES test_switch_sources.cpp LIBS toolsight_input)
toolsight_test(NAME test_input_serial SOURCES test_serial_switch.cpp LIBS toolsight_input util)
