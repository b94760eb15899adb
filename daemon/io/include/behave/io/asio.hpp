// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// The one place Asio is included: g++ 12 needs <utility> before Asio 1.18's headers.
#include <utility>

#include <boost/asio.hpp>

namespace behave::io {
namespace asio = boost::asio;
}  // namespace behave::io
