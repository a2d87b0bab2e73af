description: A Fast DDS discovery server in one network namespace (the set-up recommended over Wi-Fi).
args:
  ns: ""
  address: ""
processes:
  - name: discovery
    command: [ip, netns, exec, "${ns}", fastdds, discovery, -i, "0", -l, "${address}", -p, "11811"]
