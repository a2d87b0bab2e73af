// kestrel-test-params: the smallest component with a parameter file, so the integration tests
// can check what every Kestrel process does with a bad configuration or a second instance,
// without needing a real component. It reads its parameters, then idles until stopped.
#include "kestrel/runtime/component.hpp"

using namespace kestrel::runtime;

int main(int argc, char** argv) {
  ComponentSpec spec{"test-params", "Reads a parameter file and idles (tests start-up checks)",
                     [](Node& node, const kestrel::Config& config) {
                       double rate = config.get_double("rate_hz", 0.1, 1000.0);
                       config.get<std::string>("label");
                       config.child("limits").get<int>("count");
                       node.every(std::chrono::duration<double>(1.0 / rate), [] {});
                       return std::shared_ptr<void>();
                     },
                     true, {}, "kestrel-test-params", {}};
  return run_component(argc, argv, spec);
}
