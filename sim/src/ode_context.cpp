#include "ode_context.hpp"

#include <ode/ode.h>

#include <cstdarg>
#include <mutex>

namespace walk::sim::detail {

static_assert(sizeof(dReal) == sizeof(double),
              "walk::sim expects ODE built in double precision (dDOUBLE)");

namespace {

thread_local std::int64_t t_messages = 0;

void countMessage(int /*errnum*/, const char* /*msg*/, va_list /*ap*/) { ++t_messages; }

// Per-thread ODE data: allocated on first use in a thread, released at thread exit.
struct ThreadData {
  ThreadData() { dAllocateODEDataForThread(dAllocateMaskAll); }
  ~ThreadData() { dCleanupODEAllDataForThread(); }
};

}  // namespace

void ensureOdeThread() {
  static std::once_flag once;
  std::call_once(once, [] {
    dInitODE2(0);
    dSetMessageHandler(&countMessage);
  });
  thread_local ThreadData data;
  (void)data;
}

std::int64_t odeMessageCount() { return t_messages; }

}  // namespace walk::sim::detail
