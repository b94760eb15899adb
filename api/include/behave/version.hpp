// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The SDK's ABI version. A plugin built against one ABI version is refused by a host of
// another: bump it whenever a type in this directory changes layout or meaning.
#include <cstdint>

namespace behave {

inline constexpr std::uint32_t sdk_abi_version = 2;  // 2: Context::preempted, no Proposal::holding

}  // namespace behave
