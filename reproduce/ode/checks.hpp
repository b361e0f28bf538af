#pragma once
// The sections of cgcm-ode-checks (README.md): each writes its CSV tables (and, with plots,
// gnuplot PNGs) into dir and prints a summary line.
#include <filesystem>

namespace cgcm::ode_checks {

void cooling(const std::filesystem::path& dir, bool plots);                 // 1. checks_cooling_shear.cpp
void shear(const std::filesystem::path& dir, bool plots, bool quick);       // 2. checks_cooling_shear.cpp
void compaction(const std::filesystem::path& dir, bool plots);              // 3. checks_compaction_two_fluid.cpp
void two_fluid(const std::filesystem::path& dir, bool plots);               // 4. checks_compaction_two_fluid.cpp
void tolerance_tables(const std::filesystem::path& dir);                    // 6. checks_cost.cpp
void stiff(const std::filesystem::path& dir, bool quick);                   // 6b. checks_cost.cpp

}  // namespace cgcm::ode_checks
