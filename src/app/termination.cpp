#include "app/termination.h"

#include <csignal>
#include <initializer_list>

namespace wp {
namespace {

volatile std::sig_atomic_t requested = 0;

extern "C" void noteTermination(int) {
  requested = 1;
}

}  // namespace

void catchTerminationSignals(bool on) {
  requested = 0;
  for (const int signal : {SIGTERM, SIGINT, SIGHUP})
    std::signal(signal, on ? noteTermination : SIG_DFL);
}

bool terminationRequested() {
  return requested != 0;
}

}  // namespace wp
