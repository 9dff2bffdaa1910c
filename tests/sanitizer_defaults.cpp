// The sanitizer build's run-time options (scripts/sanitize.sh), compiled
// into every executable of that build only (CMakeLists.txt), so that the
// app, the tests and the benchmarks run with them however they are started.
// The runtimes call these weak hooks at start-up; an ASAN_OPTIONS,
// UBSAN_OPTIONS or LSAN_OPTIONS in the environment still overrides them.

// Stack use after return and initialization-order bugs as well.
extern "C" const char* __asan_default_options() {
  return "detect_stack_use_after_return=1:check_initialization_order=1:strict_init_order=1";
}

// A finding stops the process with its stack (-fno-sanitize-recover=all).
extern "C" const char* __ubsan_default_options() { return "print_stacktrace=1:halt_on_error=1"; }

// Mesa's OSMesa allocates per-thread GL dispatch and context state in
// OSMesaMakeCurrent and keeps it until the process exits (480-1800 bytes
// per process, whatever the number of frames drawn: not a growing leak).
// Every leak the render and app tests reported had libOSMesa in its
// allocation stack; none lay in bubblebed's code alone.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
