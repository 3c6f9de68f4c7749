// host/backend: the ticks of the active sets (kernels/common/active_set.h) that both backends
// keep the same way: one tick per sub-pass, and the epoch before which no node's last evaluation
// stands (another kind of pass, new scales, restored positions; every sub-pass when active sets
// are off, so that every node is evaluated).
#pragma once

#include <cstdlib>
#include <cstring>

namespace hexsmooth {

class ActiveClock {
 public:
  enum class Pass { kNone, kPlain, kSmart, kGuarded, kOptimize };

  // Off where the plan says so, or HEXSMOOTH_ACTIVE_SETS=0 (to time the full passes).
  explicit ActiveClock(bool active_sets) : active_(active_sets && !env_off()) {}

  bool active() const { return active_; }

  // Before a pass: an evaluation in a pass of another kind computed something else.
  void enter(Pass pass) {
    if (pass != pass_) invalidate(), pass_ = pass;
  }
  void invalidate() { epoch_ = tick_ + 1; }
  // Before each sub-pass (an empty one too: the ghost exchange after it stamps at its tick).
  void next_sub_pass() {
    ++tick_;
    if (!active_) epoch_ = tick_;
  }
  int tick() const { return tick_; }
  int epoch() const { return epoch_; }

  static bool env_off() {
    const char* env = std::getenv("HEXSMOOTH_ACTIVE_SETS");
    return env && std::strcmp(env, "0") == 0;
  }

 private:
  bool active_;
  Pass pass_ = Pass::kNone;
  int tick_ = 0, epoch_ = 1;  // stamps start at 0: nothing stands before the first sub-pass
};

}  // namespace hexsmooth
