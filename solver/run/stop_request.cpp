#include "solver/run/stop_request.hpp"

namespace bubblebed {
namespace {

volatile std::sig_atomic_t g_stop_requested = 0;
extern "C" void on_stop_signal(int) { g_stop_requested = 1; }

}  // namespace

SignalStop::SignalStop() {
  g_stop_requested = 0;
  old_int_ = std::signal(SIGINT, on_stop_signal);
  old_term_ = std::signal(SIGTERM, on_stop_signal);
}

SignalStop::~SignalStop() {
  std::signal(SIGINT, old_int_);
  std::signal(SIGTERM, old_term_);
}

bool SignalStop::requested() const { return g_stop_requested != 0; }

}  // namespace bubblebed
