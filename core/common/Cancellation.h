#pragma once
// Cooperative cancellation: the GUI keeps a CancellationSource per job and cancels a stale one;
// the predictor polls the token at least once per iteration and stops with Cancelled.

#include <atomic>
#include <memory>
#include <stdexcept>

namespace mensura {

class Cancelled : public std::runtime_error {
public:
  Cancelled() : std::runtime_error("cancelled") {}
};

class CancellationToken {
public:
  CancellationToken() = default; // a token that is never cancelled
  bool isCancelled() const { return flag_ && flag_->load(std::memory_order_relaxed); }
  void throwIfCancelled() const {
    if (isCancelled()) throw Cancelled();
  }

private:
  friend class CancellationSource;
  explicit CancellationToken(std::shared_ptr<const std::atomic<bool>> flag)
      : flag_(std::move(flag)) {}
  std::shared_ptr<const std::atomic<bool>> flag_;
};

class CancellationSource {
public:
  CancellationSource() : flag_(std::make_shared<std::atomic<bool>>(false)) {}
  void cancel() { flag_->store(true, std::memory_order_relaxed); }
  CancellationToken token() const { return CancellationToken(flag_); }

private:
  std::shared_ptr<std::atomic<bool>> flag_;
};

} // namespace mensura
