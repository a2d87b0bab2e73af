description: >-
  The streams kestrel-bench-stream-rate measures by default: kestrel-sim on the ground facing a
  box (tests/integration/mapping/box_ahead.yaml, as integration_map_sim), truth-fed scans from its
  depth frames, kestrel-map publishing map/local.
args:
  scenario: tests/integration/mapping/box_ahead.yaml
  fc_port: "24980"
  gcs_port: "24940"
  camera: "camera.extrinsic.translation_m=[0.1, 0.0, 1.0]"
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${scenario}", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${gcs_port}", --set, "${camera}"]
  - name: scans
    command: [kestrel-test-truth-scan-pub, --sim-set, "${camera}"]
  - name: map
    command: [kestrel-map, --set, "persistence.save_on_exit=false"]
