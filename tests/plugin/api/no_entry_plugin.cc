// A shared library that is not a keyanim plugin: it loads, but exports none
// of the entry points loader.h requires, so PluginLibrary::Load must refuse
// it by naming the first missing one (loader_test.cc).
extern "C" __attribute__((visibility("default"))) int unrelated_symbol() { return 1; }
