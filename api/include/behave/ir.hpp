// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#pragma once
// Infrared characters received by the omni, left and right receivers (packets 17, 52, 53)
// and the dock beams they encode (create2-oi.md §5).
#include <cstdint>

namespace behave {

struct DockBeams {
  bool red_buoy = false;
  bool green_buoy = false;
  bool force_field = false;

  constexpr bool any() const { return red_buoy || green_buoy || force_field; }
  constexpr bool operator==(const DockBeams&) const = default;
};

struct IrCharacter {
  std::uint8_t code = 0;  // 0 = nothing received

  // Roomba 600 Home Base: 0xA0 + force field 1 + green 4 + red 8 (162 is a virtual wall).
  constexpr bool is_home_base() const { return (code & 0xF0) == 0xA0 && (code & 0x02) == 0; }
  // Older Discovery charger: 0xF0 + force field 2 + green 4 + red 8.
  constexpr bool is_discovery_dock() const { return (code & 0xF0) == 0xF0 && (code & 0x01) == 0; }

  // The beams of either dock model, decomposed with bit operations; none for any other code.
  constexpr DockBeams dock() const {
    if (is_home_base()) {
      return {(code & 0x08) != 0, (code & 0x04) != 0, (code & 0x01) != 0};
    }
    if (is_discovery_dock()) {
      return {(code & 0x08) != 0, (code & 0x04) != 0, (code & 0x02) != 0};
    }
    return {};
  }

  constexpr bool operator==(const IrCharacter&) const = default;
};

// Beams seen by several receivers, OR-ed as the robot itself does for one receiver.
constexpr DockBeams fuse(DockBeams a, DockBeams b) {
  return {a.red_buoy || b.red_buoy, a.green_buoy || b.green_buoy, a.force_field || b.force_field};
}

// The Home Base character for a set of beams, as the simulator's dock sends it.
constexpr IrCharacter home_base_character(DockBeams beams) {
  if (!beams.any()) return {};
  return {static_cast<std::uint8_t>(0xA0 | (beams.force_field ? 0x01 : 0) |
                                    (beams.green_buoy ? 0x04 : 0) | (beams.red_buoy ? 0x08 : 0))};
}

}  // namespace behave
