description: A running publisher, and a script that checks what kestrel topic list/echo/hz and top print about it.
args:
  tests_dir: tests/integration
processes:
  - name: pub
    command: [kestrel-test-image-pub, --frames, "100000", --width, "64", --height, "48", --match-timeout, "60"]
  - name: check
    command: [bash, "${tests_dir}/check_cli.sh", "${bin_dir}"]
    exit_with: true
    delay_s: 0.5
