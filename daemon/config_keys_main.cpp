// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Build tool, not installed: prints every key behaved.toml's parser reads, with the values it
// accepts, one "key<TAB>values" line each, for docs/man/behaved.toml.py to make the man page.
#include <iostream>

#include "behave/core/config.hpp"

int main() {
  for (const auto& [key, values] : behave::core::config_catalogue())
    std::cout << key << '\t' << values << '\n';
}
