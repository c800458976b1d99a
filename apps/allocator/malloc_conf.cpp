// SPDX-License-Identifier: GPL-3.0-or-later
// jemalloc's options for the programs that link it (cmake/HovcovDependencies.cmake, the
// hovcov_allocator target): freed pages stay with the process instead of being returned to the
// system after ten seconds. A simulation builds one diagram per step, each about the size of the
// last; returning the pages and faulting them in again made a two-thread build of 10^5 sites
// 10-20% slower than with glibc's malloc (README, "Performance"). MALLOC_CONF still overrides.
extern "C" {
const char* malloc_conf = "dirty_decay_ms:-1,muzzy_decay_ms:-1";
}
