// CPU time of this process, for rates measured on a shared machine (bench,
// demo, dataset): steadier than wall time when other work competes for the cores.
#pragma once

#include <sys/resource.h>

namespace palpebra::cli {

// Seconds of CPU (user + system) used by this process (`who` RUSAGE_SELF) or
// by its waited-for children (RUSAGE_CHILDREN: ffmpeg).
inline double cpu_seconds_of(int who) {
  rusage u{};
  getrusage(who, &u);
  return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) + 1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}
// This process and its waited-for children together.
inline double cpu_seconds() { return cpu_seconds_of(RUSAGE_SELF) + cpu_seconds_of(RUSAGE_CHILDREN); }

}  // namespace palpebra::cli
