# Recording and replay (kestrel record / play / bag), checked by readers Kestrel did not write
# (@mcap/core and Foxglove's decoders, tests/js). The flight's own recording is checked by the e2e
# flights (tests/e2e/flight.sh runs check_recording.js on flight.mcap).
set(here ${CMAKE_CURRENT_SOURCE_DIR})
# record -> play -> record: the same messages per topic, in the same order, with the same bytes.
kestrel_script_test(NAME integration_recording_roundtrip DOMAIN 116 TIMEOUT 180 COMMAND ${here}/roundtrip.sh)
# kill -9 mid-recording: readable up to the last complete chunk, at most that chunk (1 s) lost, recoverable.
kestrel_script_test(NAME integration_recording_crash DOMAIN 117 TIMEOUT 180 COMMAND ${here}/crash.sh)
# Not MCAP, wrong magic, truncated, bad CRC, unknown encoding, unregistered type, undecodable, full disk.
kestrel_script_test(NAME integration_recording_bad_input DOMAIN 118 TIMEOUT 240 COMMAND ${here}/bad_input.sh)
