description: kestrel-capture replays a folder (with ground-truth odometry); kestrel-test-capture-check judges its topics.
args:
  dir: ""        # the folder to replay
  expect: ""     # the kestrel-test-capture-tum folder holding expected.csv
  record: ""     # --record-dir of kestrel-capture; empty: no recording
  skipped: "-1"  # frames_skipped_corrupt capture's health must report
processes:
  - name: check
    command: [kestrel-test-capture-check, --expect, "${expect}", --odometry, "1", --skipped, "${skipped}"]
    exit_with: true
  - name: capture
    # The generated frames are the D455's 848x480 (config/capture.yaml's TUM camera is TUM's 640x480).
    command: [kestrel-capture, --set, "replay.path=${dir}", --set, "replay.odometry.publish=true",
              --set, replay.tum.camera.width=848, --set, replay.tum.camera.height=480, --set, replay.tum.camera.fx=426,
              --set, replay.tum.camera.fy=426, --set, replay.tum.camera.cx=424, --set, replay.tum.camera.cy=240,
              --set, "replay.wait_for_subscriber_s=10", --record-dir, "${record}"]
    delay_s: 0.2
