#pragma once

// The small Kautham robot the corpus's problem files name (kautham-arm.urdf), and fuzz_kautham
// reads its inputs beside: one revolute joint, a visual-only base and a collision box.

namespace sinergia::corpus {

inline const char* const kKauthamArmUrdf = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="a"><visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual></link>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><origin xyz="0 0 0.1"/><axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
  <link name="b"><collision><geometry><box size="0.3 0.04 0.04"/></geometry></collision></link>
</robot>
)";

}  // namespace sinergia::corpus
