description: kestrel-sim alone; a MAVLink client flies it over UDP, and its depth stream, camera_info and truth are checked on DDS.
args:
  tests_dir: tests/integration
  fc_port: "14580"
  gcs_port: "14540"
processes:
  - name: sim
    command: [kestrel-sim, --set, "link.bind_port=${fc_port}", --set, "link.remote_port=${gcs_port}"]
  - name: check
    command: [bash, "${tests_dir}/check_sim.sh", "${bin_dir}", "${fc_port}", "${gcs_port}"]
    exit_with: true
    delay_s: 1.0
