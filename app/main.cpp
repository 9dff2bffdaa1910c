#include <csignal>
#include <iostream>

#include "app/cli.hpp"

int main(int argc, char** argv) {
  // a file-size limit (ulimit -f) makes a write fail with EFBIG, which the
  // run reports like a full disk (exit 4, the last checkpoint kept),
  // instead of the default SIGXFSZ killing the process mid-write
  std::signal(SIGXFSZ, SIG_IGN);
  return bubblebed::run_cli(argc, argv, std::cout, std::cerr);
}
