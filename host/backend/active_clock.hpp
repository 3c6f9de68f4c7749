// host/backend: the ticks of the active sets (kernels/common/active_set.h) that both backends
// keep the same way: one tick per sub-pass, and the epoch before which no node's last evaluation
// stands (another kind of pass, new scales, restored positions; every sub-pass when active sets
// are off, so that every node is evaluated).
#pragma once

#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "backend/backend.hpp"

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
  // Before a Laplacian pass. A guarded pass's steps also depend on the marks (which nodes take the
  // smart acceptance), so marks made since the last guarded pass start a new epoch too.
  void enter(LaplaceStep step) {
    enter(step == LaplaceStep::kPlain   ? Pass::kPlain
          : step == LaplaceStep::kSmart ? Pass::kSmart
                                        : Pass::kGuarded);
    if (step == LaplaceStep::kGuarded && marks_ != guarded_marks_)
      invalidate(), guarded_marks_ = marks_;
  }
  // After each marking of the targets (mark_targets).
  void marks_changed() { ++marks_; }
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
  int64_t marks_ = 0, guarded_marks_ = -1;  // markings so far; at the last guarded pass
};

}  // namespace hexsmooth
