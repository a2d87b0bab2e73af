// Stepped replay from the keyboard or a pipe: each line on stdin lets frames go — an empty line
// one, a number that many; "q" stops the process. Read on a thread of its own with poll(), so
// it ends promptly when the process does. EOF ends stepping (no more frames go).
#pragma once

#include <atomic>
#include <functional>
#include <thread>

namespace kestrel::capture::process {

class StepInput {
 public:
  StepInput(std::function<void(int frames)> on_step, std::function<void()> on_quit);
  ~StepInput();  // stops the thread

 private:
  void loop();
  std::function<void(int)> on_step_;
  std::function<void()> on_quit_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

}  // namespace kestrel::capture::process
