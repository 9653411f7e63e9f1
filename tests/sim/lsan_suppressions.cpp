// LeakSanitizer's default suppressions for the sim test binaries (only read in ASan builds, e.g.
// `ctest --preset asan`). Mesa's OSMesa keeps a few framebuffer structs of each context after
// OSMesaDestroyContext (about 1.5 KB a process) and llvmpipe's LLVM JIT some more; without this,
// every test that renders would fail the leak check. Leaks of our own code are still reported.
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\nleak:libLLVM\n"; }
