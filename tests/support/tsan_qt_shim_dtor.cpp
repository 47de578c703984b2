// Part of the TSan shim for Qt (tsan_qt_shim.cpp): QObject's destructor, which C++ cannot redefine (a
// destructor body would destroy the members again), so it is defined by its mangled names here, in a
// file that includes no Qt header, and forwards to Qt's own definition.
//
// Models: ~QObject removes the events still posted to the object and deletes its connections' slot
// objects under Qt's post-list and signal-slot mutexes, so everything a poster did before posting to it,
// and every emission that released its key, happens before. Acquires the object's delivery key.
#include <dlfcn.h>

#include <cstdio>
#include <cstdlib>

void slamrTsanShimAcquireBeforeDestruction(void* object);  // tsan_qt_shim.cpp

namespace {
using Destructor = void (*)(void*);

Destructor realDestructor(const char* mangled) {
  void* f = dlsym(RTLD_NEXT, mangled);
  if (f == nullptr) {
    std::fprintf(stderr, "tsan_qt_shim: %s not found after the executable\n", mangled);
    std::abort();
  }
  return reinterpret_cast<Destructor>(f);
}
}  // namespace

extern "C" void _ZN7QObjectD2Ev(void* self) {  // QObject::~QObject(), base-object destructor
  static const Destructor real = realDestructor("_ZN7QObjectD2Ev");
  slamrTsanShimAcquireBeforeDestruction(self);
  real(self);
}

extern "C" void _ZN7QObjectD1Ev(void* self) {  // QObject::~QObject(), complete-object destructor
  static const Destructor real = realDestructor("_ZN7QObjectD1Ev");
  slamrTsanShimAcquireBeforeDestruction(self);
  real(self);
}
