description: A required process dies; the launch must stop the other and exit non-zero.
args:
  tests_dir: tests/integration
processes:
  - name: steady
    command: [kestrel-test-params, --config, "${tests_dir}/config/test_params.yaml", --name, steady]
  - name: dies
    command: [sh, -c, "sleep 1; exit 5"]
