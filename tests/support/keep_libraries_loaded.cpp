// Preloaded by tools/test --asan (LD_PRELOAD): dlclose keeps every library
// mapped until the process exits. LeakSanitizer checks at exit; by then the
// Vulkan loader has unloaded the driver and the layers at vkDestroyInstance,
// so memory they still held from their globals reads as leaked from
// "<unknown module>", a report no suppression can name. Kept mapped, what a
// library holds from its globals is reachable (not a leak), and a real leak
// inside a library names its module, so tests/lsan.supp can list it.
extern "C" int dlclose(void* handle);
extern "C" int dlclose(void* handle) {
  (void)handle;
  return 0;
}
