// Read by ThreadSanitizer's runtime only (an unsanitized build never calls it). GLib's GRWLock, which
// GObject's type system takes on every type check, looks to ThreadSanitizer's deadlock detector like a
// read lock that is never released; after 64 of them the detector aborts. Its lock-order checks are
// therefore off for the Aravis tests (and their ravon-fake-stereo children); race detection stays on.
extern "C" const char* __tsan_default_options() {
  return "detect_deadlocks=0";
}
