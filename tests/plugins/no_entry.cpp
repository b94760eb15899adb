// A shared object that is not a behave plugin: no descriptor entry point.
extern "C" __attribute__((visibility("default"))) int not_a_plugin() {
  return 42;
}
