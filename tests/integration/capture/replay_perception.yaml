description: kestrel-capture replays a simulator-rendered TUM folder with its ground truth as odometry into kestrel-perception; kestrel-test-capture-perception-check judges perception/obstacles.
args:
  dir: ""  # the kestrel-test-capture-tum folder
processes:
  - name: check
    command: [kestrel-test-capture-perception-check, --expect, "${dir}"]
    exit_with: true
  - name: perception
    command: [kestrel-perception]
    delay_s: 0.2
  - name: capture
    # The generated frames are the D455's 848x480 (config/capture.yaml's TUM camera is TUM's 640x480).
    command: [kestrel-capture, --set, "replay.path=${dir}", --set, "replay.odometry.publish=true",
              --set, replay.tum.camera.width=848, --set, replay.tum.camera.height=480, --set, replay.tum.camera.fx=426,
              --set, replay.tum.camera.fy=426, --set, replay.tum.camera.cx=424, --set, replay.tum.camera.cy=240,
              --set, "replay.wait_for_subscriber_s=20"]
    delay_s: 0.5
