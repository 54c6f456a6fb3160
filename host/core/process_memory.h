// A process's resident memory, as /proc/PID/statm says: the watchdog's memory budget, watch
// --stats and the soak test all read it the same way.
#pragma once

#include <cstddef>

namespace tamarin {

// Resident KiB of process `pid` (0 = this one); 0 when it cannot be read (a process gone).
std::size_t resident_kib(int pid = 0);

}  // namespace tamarin
