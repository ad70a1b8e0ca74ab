/* Preloaded with the ASan runtime by `./convoy test --sanitize` (docs/robustness.md).
 *
 * LeakSanitizer asks __lsan_is_turned_off() before its leak check at exit. The runtime is preloaded
 * into every process of the test run, because Debian's nodelet manager (uninstrumented) loads our
 * instrumented nodelets; but Python (rostest, roslaunch, the Python test nodes), make and the
 * manager itself never free their heaps at exit, outside our code. So the leak check runs only in
 * executables of our own build (gtests, our nodes): those under CONVOY_LSAN_EXE_PREFIX. */
#include <limits.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int __lsan_is_turned_off(void)
{
  const char* prefix = getenv("CONVOY_LSAN_EXE_PREFIX");
  char exe[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (prefix == NULL || prefix[0] == '\0' || n <= 0)
    return 1;
  exe[n] = '\0';
  return strncmp(exe, prefix, strlen(prefix)) != 0;
}
