// The tracking loop of every caller of the tracker (paper mode, auto mode's legs, the
// firmware): steps a SphereTracker until the trace ends, asks the caller's stop
// condition every few steps and hands each step to the caller.
//
// Header-only: no allocation, no I/O, no exceptions and no clock. The stop condition
// belongs to the caller (a wall-clock budget on the host, a buffer's capacity on the
// firmware), and so does what happens to each step's point.
#pragma once

#include "homotopath/sphere_tracker.hpp"

namespace homotopath {

/// Runs `tracker` until its trace ends and returns how it ended.
///
/// `stop()` (returns bool) is asked before each step whose number from the start
/// (TrackerState::steps before the step) is a multiple of `stop_stride` (>= 1): a
/// condition that costs more than a small fraction of a step is asked every few steps.
/// When it answers true the tracker stops (TrackStatus::time_limit).
///
/// `on_step(record, status)` is called after every step taken, with the step's record
/// and the tracker's status after it, and returns the status the trace goes on with:
/// `status` itself, or another one (e.g. `collision` for a chord that the caller's own
/// check refuses, `max_steps` for the caller's own step budget), which ends the trace
/// there and is returned (the tracker itself is left as it is).
template <class T, class Stop, class OnStep>
TrackStatus trace(SphereTracker<T>& tracker, long stop_stride, Stop&& stop, OnStep&& on_step) {
  StepRecord<T> record;
  TrackStatus status = tracker.state().status;
  while (status == TrackStatus::tracking) {
    if (tracker.state().steps % stop_stride == 0 && stop()) {
      tracker.stop();
      return tracker.state().status;
    }
    status = tracker.step(&record);
    if (record.step == 0) break;  // the tracker ended without a step (its step budget)
    status = on_step(static_cast<const StepRecord<T>&>(record), status);
  }
  return status;
}

}  // namespace homotopath
