description: The flight-controller bridge alone, on the companion computer (PX4 SITL/companion UDP by default; pass link=serial for a TELEM UART).
args:
  autopilot: px4              # px4 | ardupilot
  link: udp                   # udp | serial
  device: /dev/ttyTHS1        # serial device
  baud: "921600"
  rate_hz: "50"               # setpoint rate, 50..100
  priority: "0"               # setpoint thread SCHED_FIFO priority (0: normal scheduling)
processes:
  - name: fc_bridge
    command: [kestrel-fc-bridge, --set, "autopilot=${autopilot}", --set, "link.type=${link}",
              --set, "link.serial.device=${device}", --set, "link.serial.baud=${baud}",
              --set, "setpoints.rate_hz=${rate_hz}", --set, "setpoints.realtime_priority=${priority}"]
