// LeakSanitizer suppressions for our tests under --config=asan (linked into
// every vamrmp_cc_test; without LeakSanitizer the hook is never called).
// Each is a leak inside a Debian library with nothing of ours holding it;
// leaks in our own code still fail a test.
//
// libassimp 5: two objects (2.4 KB) left allocated per process once it has
// imported a file (geometry/mesh_loader.cc owns its Assimp::Importer on the
// stack, and the scene goes with it).
// liburdfdom_model 3: when urdf::parseURDF rejects a URDF with a loop or two
// roots it returns null, and the links it had already joined to each other
// keep each other alive (robot_loader_test's bad-input cases).
extern "C" const char* __lsan_default_suppressions() {
  return "leak:libassimp.so\n"
         "leak:liburdfdom_model.so\n";
}
