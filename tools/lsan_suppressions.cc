// LeakSanitizer suppressions for our tests under --config=asan (linked into
// every vamrmp_cc_test; without LeakSanitizer the hook is never called).
//
// Debian's libassimp 5 leaves two objects (2.4 KB) allocated per process
// once it has imported a file, inside the library, with nothing of ours on
// the stack (geometry/mesh_loader.cc owns its Assimp::Importer on the stack
// and frees the scene with it). Leaks in our own code still fail a test.
extern "C" const char* __lsan_default_suppressions() { return "leak:libassimp.so\n"; }
