#pragma once
// Hand-built snapshots for the analysis tests.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "solver/io/snapshot.hpp"

namespace cgcm::analysis::testing {

inline constexpr double rho = 1500.0;  // material density [kg/m^3]

inline void add_particle(io::Snapshot& s, cgcm::Vec3 x, double r, cgcm::Vec3 v = {}) {
  s.id.push_back(static_cast<std::uint32_t>(s.id.size()));
  s.material.push_back(0);
  s.radius.push_back(r);
  s.mass.push_back(rho * 4.0 / 3.0 * std::numbers::pi * r * r * r);
  s.position.push_back(x);
  s.velocity.push_back(v);
  s.angular_velocity.push_back({});
  s.force.push_back({});
}

inline void add_pair(io::Snapshot& s, std::uint32_t i, std::uint32_t j, cgcm::Vec3 branch, cgcm::Vec3 fn,
                     cgcm::Vec3 ft = {}, bool in_contact = true) {
  auto& c = s.contacts;
  c.id_i.push_back(i);
  c.id_j.push_back(j);
  c.branch.push_back(branch);
  c.force_normal.push_back(fn);
  c.force_tangential.push_back(ft);
  c.overlap.push_back(0.0);
  c.in_contact.push_back(in_contact ? 1 : 0);
}

}  // namespace cgcm::analysis::testing
