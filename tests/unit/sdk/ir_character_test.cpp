// SPDX-License-Identifier: BSD-3-Clause
// Copyright (c) 2026, The behave authors
#include "behave/ir.hpp"

#include <gtest/gtest.h>

namespace behave {
namespace {

TEST(IrCharacter, HomeBaseCodesDecomposeIntoTheirBeams) {
  EXPECT_EQ(IrCharacter{161}.dock(), (DockBeams{false, false, true}));
  EXPECT_EQ(IrCharacter{164}.dock(), (DockBeams{false, true, false}));
  EXPECT_EQ(IrCharacter{168}.dock(), (DockBeams{true, false, false}));
  EXPECT_EQ(IrCharacter{172}.dock(), (DockBeams{true, true, false}));
  EXPECT_EQ(IrCharacter{173}.dock(), (DockBeams{true, true, true}));
}

TEST(IrCharacter, DiscoveryChargerCodesDecomposeIntoTheirBeams) {
  EXPECT_EQ(IrCharacter{242}.dock(), (DockBeams{false, false, true}));
  EXPECT_EQ(IrCharacter{250}.dock(), (DockBeams{true, false, true}));
  EXPECT_EQ(IrCharacter{254}.dock(), (DockBeams{true, true, true}));
}

TEST(IrCharacter, RemoteVirtualWallAndNothingAreNotDockBeams) {
  EXPECT_FALSE(IrCharacter{0}.dock().any());
  EXPECT_FALSE(IrCharacter{162}.dock().any());   // virtual wall
  EXPECT_FALSE(IrCharacter{130}.dock().any());   // remote forward
  EXPECT_FALSE(IrCharacter{0x2B}.dock().any());  // auto-on virtual wall, red beam
}

TEST(IrCharacter, HomeBaseCharacterIsTheInverseOfDock) {
  for (int code : {161, 164, 165, 168, 169, 172, 173}) {
    const IrCharacter ir{static_cast<std::uint8_t>(code)};
    EXPECT_EQ(home_base_character(ir.dock()), ir) << code;
  }
  EXPECT_EQ(home_base_character({}).code, 0);
}

TEST(IrCharacter, FuseOrsTheBeamsOfTwoReceivers) {
  EXPECT_EQ(fuse(IrCharacter{164}.dock(), IrCharacter{169}.dock()), (DockBeams{true, true, true}));
}

}  // namespace
}  // namespace behave
