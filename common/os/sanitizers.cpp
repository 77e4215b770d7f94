// The sanitizers' settings, compiled into every binary of a -DCGLAB_SANITIZE=ON build (cglab, its child
// renders, the test binaries, their discovery runs, the lesson runtime's window linked alone: it is the lesson
// runtime's), so no environment has to carry them: every report is
// fatal, and the leaks that are not ours (Mesa's and LLVM's JIT state, kept until exit) are suppressed by
// library. Without the sanitizers this file defines nothing.
#if defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CGLAB_ASAN 1
#endif
#endif
#if defined(__SANITIZE_ADDRESS__)
#define CGLAB_ASAN 1
#endif

#ifdef CGLAB_ASAN
extern "C" {
const char* __asan_default_options() { return "abort_on_error=0:halt_on_error=1:detect_stack_use_after_return=0"; }
const char* __ubsan_default_options() { return "halt_on_error=1:print_stacktrace=1"; }
const char* __lsan_default_suppressions() {
  return "leak:libgallium\n"      // llvmpipe: shader variants and JIT code cached for the process
         "leak:libLLVM\n"         // LLVM's JIT, used by llvmpipe
         "leak:libEGL_mesa\n"     // the EGL display, kept until exit
         "leak:libGLX_mesa\n"
         "leak:libglapi\n"
         "leak:libdrm\n"
         "leak:libX11\n"          // Xvfb's client side in the window test
         "leak:libglfw\n"
         // llvmpipe's JIT-compiled code callocs two 56-byte blocks a process that are never freed; the fast
         // unwinder stops in the JIT frames (no module, no name), so only the allocator's own frame can be
         // matched. Our code allocates with new (it calls no calloc), so this hides no leak of ours.
         // (symbolized as calloc in cglab, as __interceptor_calloc in the lesson runtime's window linked alone)
         "leak:^calloc$\n"
         "leak:^__interceptor_calloc$\n"
         // Mesa's EGL reallocs one 128-byte block a process that it keeps (libEGL_mesa, as the slow unwinder,
         // fast_unwind_on_malloc=0, shows it); the fast one stops in a frame without a module there too. No code
         // of ours calls realloc (grep: none in common/, chapters/, tests/; stb's is in the browser build only).
         "leak:^realloc$\n"
         "leak:^__interceptor_realloc$\n";
}
}
#endif
