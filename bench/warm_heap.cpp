// Every benchmark measures its computation, not the VM's page faults. glibc serves blocks above
// its mmap threshold (128 kB at first) from fresh mappings and returns them on free; on these VMs
// each page of a fresh mapping then faults at about 6 us. A route that allocates its series anew
// per run (the direct routes: tens of MB per run) lost up to 80 % of its time to that, which
// inflated the ratios against it. Keeping freed memory in the heap makes a repeated run reuse it,
// as a long-lived process (a study, a search) does.
#include <malloc.h>

namespace {

const bool kWarmHeap = [] {
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, -1);  // never give the heap's top back
  return true;
}();

}  // namespace
