# Setpoint timing of the flight-controller bridge (period jitter, trajectory-to-first-setpoint
# latency) against the simulated PX4 flight controller in real time over UDP loopback.
kestrel_benchmark(NAME kestrel_bench_fc_setpoints SOURCES setpoint_timing.cpp
  LIBS kestrel_fc kestrel_planning kestrel_sim_vehicle kestrel_json Threads::Threads)  # kestrel_planning: the figure-eight is fitted with bspline_fit
# The figure-eight the closed-loop tests fly (header only).
target_include_directories(kestrel_bench_fc_setpoints PRIVATE ${CMAKE_SOURCE_DIR}/tests/unit/fc_bridge)
