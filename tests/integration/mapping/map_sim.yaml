description: >-
  The map server end to end: kestrel-sim on the ground facing a box (box_ahead.yaml), truth-fed
  scans from its depth frames and truth, kestrel-map; the checker waits for a map/local that marks
  the box occupied and the space in front free, with its stamps in order.
args:
  tests_dir: tests/integration/mapping
  fc_port: "24680"
  gcs_port: "24640"
  camera: "camera.extrinsic.translation_m=[0.1, 0.0, 1.0]"
processes:
  - name: sim
    command: [kestrel-sim, --scenario, "${tests_dir}/box_ahead.yaml", --set, "link.bind_port=${fc_port}",
              --set, "link.remote_port=${gcs_port}", --set, "${camera}"]
  - name: scans
    command: [kestrel-test-truth-scan-pub, --sim-set, "${camera}"]
  - name: map
    command: [kestrel-map, --set, "persistence.save_on_exit=false"]
  - name: check
    command: [kestrel-test-local-map-check, --box-min, "3.0,-0.5,0.0", --box-max, "4.0,0.5,1.5",
              --camera, "0.1,0.0,1.0"]
    exit_with: true
    delay_s: 1.0
