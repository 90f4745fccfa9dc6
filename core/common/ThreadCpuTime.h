#pragma once
// CPU time of the calling thread: what a computation cost, whatever else the machine is doing.

namespace mensura {

// Milliseconds of CPU time the calling thread has used since it started.
double threadCpuMilliseconds();

} // namespace mensura
