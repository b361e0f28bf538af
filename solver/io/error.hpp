#pragma once
// One exception type for every output/input failure: it names the file and, where there
// is one, the object inside it (HDF5 dataset or attribute, VTK array), so a user can tell
// which file is bad and what is wrong with it without a debugger.
#include <filesystem>
#include <stdexcept>
#include <string>

namespace cgcm::io {

class IoError : public std::runtime_error {
 public:
  IoError(const std::filesystem::path& file, const std::string& object, const std::string& what)
      : std::runtime_error(compose(file, object, what)), file_(file), object_(object) {}

  [[nodiscard]] const std::filesystem::path& file() const noexcept { return file_; }
  [[nodiscard]] const std::string& object() const noexcept { return object_; }

 private:
  static std::string compose(const std::filesystem::path& file, const std::string& object, const std::string& what) {
    std::string s = file.string();
    if (!object.empty()) s += ": " + object;
    return s + ": " + what;
  }
  std::filesystem::path file_;
  std::string object_;
};

}  // namespace cgcm::io
