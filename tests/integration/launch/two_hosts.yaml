description: Drone and ground station as two hosts - a publisher in one network namespace, a subscriber in another.
args:
  ns_pub: ""
  ns_sub: ""
  frames: "60"
  discovery_server: ""    # ip:port of a Fast DDS discovery server, or empty for simple discovery
  timeout_s: "30"          # how long each side waits for the other
processes:
  - name: sub
    command: [ip, netns, exec, "${ns_sub}", env, "ROS_DISCOVERY_SERVER=${discovery_server}",
              "${bin_dir}/kestrel-test-image-sub", --dds-profile, udp, --frames, "${frames}", --idle-timeout, "${timeout_s}"]
    exit_with: true
  - name: pub
    command: [ip, netns, exec, "${ns_pub}", env, "ROS_DISCOVERY_SERVER=${discovery_server}",
              "${bin_dir}/kestrel-test-image-pub", --dds-profile, udp, --frames, "${frames}", --rate-hz, "30",
              --width, "160", --height, "120", --match-timeout, "${timeout_s}", --wait-reader, test-image-sub]
    required: false
