// LazyObservation: an ObservationSource over two callbacks, for harness loops.
//
// The runner builds one per control step (or calls BeginStep) with a renderer that fills the
// images and a cheap proprio reader; Full() renders at most once per step, so a scheduler
// that asks twice, or not at all, costs one render or none.
#ifndef FORESIGHT_POLICY_SCHEDULERS_LAZY_OBSERVATION_H_
#define FORESIGHT_POLICY_SCHEDULERS_LAZY_OBSERVATION_H_

#include <functional>
#include <utility>

#include "policy/schedulers/scheduler.h"

namespace foresight {

class LazyObservation final : public ObservationSource {
 public:
  // `render` returns the full observation of the current step; `proprio` its proprio cheaply.
  LazyObservation(std::function<Observation()> render, std::function<Proprio()> proprio)
      : render_(std::move(render)), proprio_(std::move(proprio)) {}

  // Forgets the cached observation; call once per control step before Scheduler::Step.
  void BeginStep() { cached_ = false; }
  const Observation& Full() override {
    if (!cached_) {
      obs_ = render_();
      cached_ = true;
      ++renders_;
    }
    return obs_;
  }
  Proprio CurrentProprio() override { return cached_ ? obs_.proprio : proprio_(); }
  // Renders so far (for throughput accounting).
  int renders() const { return renders_; }

 private:
  std::function<Observation()> render_;
  std::function<Proprio()> proprio_;
  Observation obs_;
  bool cached_ = false;
  int renders_ = 0;
};

}  // namespace foresight

#endif  // FORESIGHT_POLICY_SCHEDULERS_LAZY_OBSERVATION_H_
