#pragma once
// Contact law composed at compile time (MercuryDPM style): PairLaw<Normal, Tangential,
// Cohesion>, each part behind the contract of contact.hpp. An empty part costs nothing:
// NoTangential removes the history storage and the tangential algebra, NoCohesion keeps
// the neighbour range at r_i + r_k. A new part (another normal law, a liquid bridge)
// plugs in here without touching the kernel (tests/dem/contact_contract_test.cpp).
#include <algorithm>

#include "solver/dem/cohesion.hpp"
#include "solver/dem/contact.hpp"
#include "solver/dem/hertz_mindlin.hpp"

namespace cgcm::dem {

template <NormalPart NormalT, TangentialPart TangentialT, CohesionPart CohesionT>
struct PairLaw {
  using Normal = NormalT;
  using Tangential = TangentialT;
  using Cohesion = CohesionT;
  static constexpr bool has_history = Tangential::has_history;
  static constexpr bool cohesive = Cohesion::active;
  // The neighbour range / (r_i + r_k): the longest of the parts' ranges. The one source
  // of it (System reads it through range_factor(Effects), effects_law.hpp).
  static constexpr double range_factor =
      std::max({Normal::range_factor, Tangential::range_factor, Cohesion::range_factor});
  static_assert(Tangential::active == Tangential::has_history,
                "the tangential force is evaluated through the pair's stored history (one Vec3 per pair)");

  [[no_unique_address]] Normal normal{};
  [[no_unique_address]] Tangential tangential{};
  [[no_unique_address]] Cohesion cohesion{};
};

}  // namespace cgcm::dem
