// GPU timestamps for graphics passes: a query pool of begin/end pairs around recorded work.
// On lavapipe they are right for render passes and wrong (near zero) for compute dispatches
// (background §8), so compute passes stay fence-timed and these time the G-buffer passes only.
// Where the queue cannot write timestamps (timestampValidBits == 0) supported() is false and
// nothing is recorded.
#pragma once

#include <cstdint>

#include <vulkan/vulkan.h>

#include "gpu/context.h"
#include "gpu/handle.h"

namespace isd::gpu {

class TimestampQueries {
 public:
  // Room for `pairs` begin/end pairs.
  TimestampQueries(const Context& context, uint32_t pairs);

  bool supported() const { return supported_; }
  uint32_t pairs() const { return pairs_; }
  // Resets every query; record before the first begin() of a submission (outside a render pass).
  void recordReset(VkCommandBuffer cmd) const;
  // Begin and end of pair `index`: a timestamp at the top of the pipe before the work and one at
  // the bottom after it, so the interval covers all of the work's stages.
  void recordBegin(VkCommandBuffer cmd, uint32_t index) const;
  void recordEnd(VkCommandBuffer cmd, uint32_t index) const;
  // Sum over the first `count` pairs of end - begin, in milliseconds; call after the submission's
  // fence. Returns 0 when unsupported.
  double sumMs(uint32_t count) const;

 private:
  const Context& context_;
  uint32_t pairs_;
  bool supported_ = false;
  double period_ns_ = 0.0;
  uint64_t valid_mask_ = 0;
  DeviceHandle<VkQueryPool> pool_;
};

}  // namespace isd::gpu
