// Importing a contour picture into the open painting (issue "Contour images as seeds"):
// the picture is read once, the particles are placed again whenever an option changes, so
// the app can preview them over the canvas, and Apply adds them as new water.
#pragma once

#include "seed/grey_image.h"
#include "seed/seed.h"

#include <string>

namespace wp {

// Whether a file is a picture we can import, by its extension (PNG, JPEG, BMP, GIF, TGA,
// PGM/PPM).
bool isPicture(const std::string& file);

class ContourImport {
 public:
  // Reads the picture and places a first preview on `canvas`. On failure returns false
  // with the reason and stays as it was.
  bool begin(const std::string& path, const Canvas& canvas, std::string& error);
  // Places the particles again after the options changed. On failure (e.g. no lines at
  // these settings) the preview is empty and `error()` says why.
  void update();
  void cancel();

  bool active() const { return active_; }
  const std::string& path() const { return path_; }
  SeedOptions options;  // edit, then update()
  const SeedResult& preview() const { return preview_; }
  const std::string& error() const { return error_; }
  bool keepAsUnderlay = true;  // show the picture under the water after Apply

 private:
  bool active_ = false;
  std::string path_;
  GreyImage image_;
  SeedResult preview_;
  std::string error_;
};

}  // namespace wp
