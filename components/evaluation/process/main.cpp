// kestrel-mission: flies the simulator's scenario through the stack and writes the report.
#include "kestrel/runtime/component.hpp"
#include "mission_process.hpp"

int main(int argc, char** argv) {
  std::string report_dir;
  kestrel::runtime::ComponentSpec spec{
      "mission", "Flies the scenario through the stack's topics and judges it by ground truth",
      [&](kestrel::runtime::Node& node, const kestrel::Config& config) {
        return std::make_shared<kestrel::evaluation::MissionProcess>(node, config, report_dir);
      },
      true,
      {{"--report-dir", "where the report folder goes (overrides report_dir)", &report_dir}},
      "kestrel-mission",
      kestrel::evaluation::mission_parameter_docs};
  return kestrel::runtime::run_component(argc, argv, spec);
}
