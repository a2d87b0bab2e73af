// Ctrl-C for the CLI's long-running commands (echo, hz, top): a flag they poll.
#pragma once

namespace kestrel::cli {
void install_interrupt_handler();
bool interrupted();
}  // namespace kestrel::cli
