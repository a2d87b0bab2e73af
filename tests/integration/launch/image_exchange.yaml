description: Two processes exchange 848x480 16UC1 depth images; the subscriber checks every byte.
args:
  profile: shm
  frames: "300"
  rate_hz: "30"
processes:
  - name: sub
    command: [kestrel-test-image-sub, --dds-profile, "${profile}", --frames, "${frames}", --idle-timeout, "15"]
    exit_with: true
  - name: pub
    command: [kestrel-test-image-pub, --dds-profile, "${profile}", --frames, "${frames}", --rate-hz, "${rate_hz}",
              --wait-reader, test-image-sub]
    required: false
    delay_s: 0.2
