# Parameters of kestrel-test-params (integration tests only).
rate_hz: 10.0     # idle timer rate, Hz, (0.1, 1000]
label: idle       # any text
limits:
  count: 3        # any integer
