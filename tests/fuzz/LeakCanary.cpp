// Leaks on purpose: the test LeakCheckIsOn runs this in the asan build and passes only when
// LeakSanitizer reports the leak, so a CI configuration that silently turned leak checking off
// (detect_leaks=0, a suppression that matches everything) fails instead.
#include <cstdio>
#include <cstdlib>

int main() {
  void* volatile leaked = std::malloc(4321);
  std::printf("allocated %p and dropped it\n", leaked);
  leaked = nullptr;
  return 0;
}
