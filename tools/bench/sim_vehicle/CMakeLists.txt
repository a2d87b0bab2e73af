# Cost of one simulated 500 Hz vehicle step: model alone, with the controller and flight logic,
# and with the MAVLink endpoint's telemetry; and of one incoming setpoint datagram.
kestrel_benchmark(NAME kestrel_bench_sim_vehicle SOURCES bench_sim_vehicle.cpp LIBS kestrel_sim_vehicle kestrel_bench_common kestrel_json)
