#pragma once
// Private to walk::sim: ODE's process-wide and per-thread initialisation.

#include <cstdint>

namespace walk::sim::detail {

/// Initialises ODE once per process (dInitODE2) and once per calling thread
/// (dAllocateODEDataForThread); the thread's ODE data is released when the thread ends.
/// Installs a message handler that counts ODE's solver messages per thread instead of
/// printing them. Safe to call from any thread, any number of times.
void ensureOdeThread();

/// Number of ODE messages raised so far on the calling thread.
std::int64_t odeMessageCount();

}  // namespace walk::sim::detail
