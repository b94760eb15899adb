// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// A shared object that is not a behave plugin: no descriptor entry point.
extern "C" __attribute__((visibility("default"))) int not_a_plugin() {
  return 42;
}
