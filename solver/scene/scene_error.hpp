#pragma once
// The one error type of scene handling: its message names the file, the line, the key
// and the allowed values, e.g.
//   scenes/gas.toml:14: [material] e_p = 1.5 is outside the allowed range (0, 1]

#include <stdexcept>
#include <string>

namespace cgcm::scene {

class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace cgcm::scene
