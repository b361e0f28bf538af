#pragma once
// The PairLaw an effect set composes (HertzNormal, MindlinTangential | NoTangential,
// NoCohesion | PlainVdw | ModifiedVdw), as a compile-time visit, and what follows from
// the law type: the neighbour range factor (PairLaw::range_factor, the one source) and
// the elastic energy of a System's contacts.
#include <stdexcept>
#include <type_traits>

#include "solver/dem/contact_energy.hpp"
#include "solver/dem/pair_law.hpp"
#include "solver/dem/system.hpp"

namespace cgcm::dem {

// visit.template operator()<Law>() for the law of `e` (rotation is not part of the law).
template <class Visitor>
decltype(auto) visit_law(const Effects& e, Visitor&& visit) {
  const auto with_cohesion = [&]<class T>() -> decltype(auto) {
    switch (e.cohesion) {
      case CohesionModel::none: return visit.template operator()<PairLaw<HertzNormal, T, NoCohesion>>();
      case CohesionModel::plain: return visit.template operator()<PairLaw<HertzNormal, T, PlainVdw>>();
      case CohesionModel::modified: return visit.template operator()<PairLaw<HertzNormal, T, ModifiedVdw>>();
    }
    throw std::invalid_argument("unknown cohesion model");
  };
  return e.friction ? with_cohesion.template operator()<MindlinTangential>()
                    : with_cohesion.template operator()<NoTangential>();
}

// Neighbour range / (r_i + r_j) of the law of `e`.
[[nodiscard]] inline double range_factor(const Effects& e) {
  return visit_law(e, []<class Law>() { return Law::range_factor; });
}

// The law with the parameters of `c` (those System's kernels use).
template <class Law>
[[nodiscard]] Law make_law(const SystemConfig& c) {
  Law law;
  if constexpr (Law::has_history) law.tangential.params = c.tangential;
  if constexpr (std::is_same_v<typename Law::Cohesion, PlainVdw>) law.cohesion.params = c.plain_vdw;
  if constexpr (std::is_same_v<typename Law::Cohesion, ModifiedVdw>) law.cohesion.params = c.modified_vdw;
  return law;
}

// Elastic energy of the contacts and cohesive pairs of `s` at its current state (after a
// step: the positions and tangential histories of the last force evaluation).
[[nodiscard]] inline ContactEnergy contact_energy(const System& s) {
  return visit_law(s.config().effects, [&]<class Law>() {
    return contact_energy(s.particles(), s.neighbours(), s.history(), s.materials(), make_law<Law>(s.config()));
  });
}

}  // namespace cgcm::dem
