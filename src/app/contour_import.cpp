#include "app/contour_import.h"

#include <cctype>
#include <filesystem>
#include <utility>

namespace wp {

bool isPicture(const std::string& file) {
  std::string ext = std::filesystem::path(file).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* picture : {".png", ".jpg", ".jpeg", ".bmp", ".gif", ".tga", ".pgm", ".ppm"}) {
    if (ext == picture) return true;
  }
  return false;
}

bool ContourImport::begin(const std::string& path, const Canvas& canvas, std::string& error) {
  GreyImage image;
  if (!loadGreyImage(path, image, error)) return false;
  SeedOptions first = options;
  first.canvas = canvas;
  SeedResult seeded;
  if (!seedFromImage(image, first, seeded, error)) {
    error = path + ": " + error;
    return false;
  }
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(path, ec);
  path_ = ec ? path : absolute.lexically_normal().string();
  image_ = std::move(image);
  options = first;
  preview_ = std::move(seeded);
  error_.clear();
  active_ = true;
  return true;
}

void ContourImport::update() {
  if (!active_) return;
  SeedResult seeded;
  std::string problem = validate(options);
  if (problem.empty() && seedFromImage(image_, options, seeded, problem)) {
    preview_ = std::move(seeded);
    error_.clear();
  } else {
    preview_ = SeedResult{};
    error_ = problem;
  }
}

void ContourImport::cancel() {
  active_ = false;
  image_ = GreyImage{};
  preview_ = SeedResult{};
  error_.clear();
}

}  // namespace wp
