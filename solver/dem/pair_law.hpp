#pragma once
// Contact law composed at compile time (MercuryDPM style): PairLaw<Normal, Tangential,
// Cohesion>. An empty part costs nothing: NoTangential removes the history storage and
// the tangential algebra, NoCohesion keeps the neighbour range at r_i + r_k.
#include "solver/dem/cohesion.hpp"
#include "solver/dem/hertz_mindlin.hpp"

namespace cgcm::dem {

template <class NormalT, class TangentialT, class CohesionT>
struct PairLaw {
  using Normal = NormalT;
  using Tangential = TangentialT;
  using Cohesion = CohesionT;
  static constexpr bool has_history = Tangential::has_history;
  static constexpr bool cohesive = Cohesion::active;
  static constexpr double range_factor = Cohesion::range_factor;

  [[no_unique_address]] Normal normal{};
  [[no_unique_address]] Tangential tangential{};
  [[no_unique_address]] Cohesion cohesion{};
};

}  // namespace cgcm::dem
