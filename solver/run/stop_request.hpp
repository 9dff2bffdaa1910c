// A stop request from outside: SIGINT (Ctrl-C) or SIGTERM, caught while a
// SignalStop lives (the handlers before it are restored after it); the
// run loop stops between two steps and the run saves its state.
#pragma once

#include <csignal>

namespace bubblebed {

class StopRequest {
 public:
  virtual ~StopRequest() = default;
  virtual bool requested() const = 0;
};

class SignalStop : public StopRequest {
 public:
  SignalStop();
  ~SignalStop() override;
  SignalStop(const SignalStop&) = delete;
  SignalStop& operator=(const SignalStop&) = delete;
  bool requested() const override;

 private:
  using Handler = void (*)(int);
  Handler old_int_, old_term_;
};

}  // namespace bubblebed
