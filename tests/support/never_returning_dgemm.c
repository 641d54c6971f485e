/* A dgemm_ that never returns, preloaded by check_blas_runtime.py to stand for a BLAS that waits
   for memory forever: the drivers' watchdog must end the process with its message. */
#include <unistd.h>

void dgemm_(void) {
  for (;;) pause();
}
