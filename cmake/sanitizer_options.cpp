// Linked into every binary of a sanitizer build (cmake/warnings.cmake): the
// options the sanitizers start with, so that tests, the CLI and the fuzz
// targets run the same way with or without ASAN_OPTIONS set.
//
// intercept_tls_get_addr=0: LLVM's sanitizer runtime up to 16 (Debian 12
// ships clang 14) takes a dynamic TLS block whose address modulo 4096
// happens to equal the size of a pre-2.25 glibc TLS header for that header,
// and at exit LeakSanitizer's tracer then reads a wild address ("Tracer
// caught signal 11", exit 1 with no leak). It hit about one run in a
// hundred here (TBB's worker threads); Mudlet/Mudlet#9930 explains the
// mechanism. Without the interceptor LeakSanitizer still scans the static
// TLS and every thread's stack.
extern "C" const char* __asan_default_options() { return "intercept_tls_get_addr=0"; }
