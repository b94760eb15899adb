// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
// Any line through the socket API's request parser: no crash, and every accepted request
// has the fields its class needs.
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "behave/core/api_request.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace behave::core;
  const auto parsed =
      parse_api_request(std::string_view(reinterpret_cast<const char*>(data), size));
  if (!parsed) {
    if (parsed.error().empty()) std::abort();  // every refusal says why
    return 0;
  }
  const ApiRequest& r = *parsed;
  if ((r.kind == ApiRequest::Kind::enable || r.kind == ApiRequest::Kind::disable) && r.name.empty())
    std::abort();
  if (r.kind == ApiRequest::Kind::drive &&
      (!std::isfinite(r.left_mm_s) || !std::isfinite(r.right_mm_s)))
    std::abort();
  if (r.kind == ApiRequest::Kind::mode && r.mode == ModeRequest::none) std::abort();
  if (r.kind == ApiRequest::Kind::watch && !(r.rate_hz > 0)) std::abort();
  if (r.id.size() > 64) std::abort();
  return 0;
}
