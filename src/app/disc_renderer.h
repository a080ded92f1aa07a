// The app's plain drawing of water: the sheet, and each particle as a disc (shaders/discs.*),
// placed between the last two simulation states by the accumulator's fraction. Also the
// debug view, particles coloured by region, drawn over the droplet renderer.
#pragma once

#include "app/sim_thread.h"
#include "io/document.h"

#include <string>
#include <vector>

namespace wp {

class DiscRenderer {
 public:
  DiscRenderer() = default;
  ~DiscRenderer();
  DiscRenderer(const DiscRenderer&) = delete;
  DiscRenderer& operator=(const DiscRenderer&) = delete;

  // Compiles the shaders; false with the GLSL log when they do not build.
  bool init(std::string& error);
  // Fills the canvas with the sheet's colour (and the rest of the window with a darker grey).
  void drawSheet(const Document& doc, int fbWidth, int fbHeight, double pixelsPerPoint);
  // Discs in water blue, or coloured by region.
  void drawDiscs(const SimFrame& frame, const Document& doc, int fbWidth, int fbHeight,
                 double pixelsPerPoint, bool byRegion);

 private:
  unsigned program_ = 0, vao_ = 0, corners_ = 0, instances_ = 0;
  std::vector<float> data_;
};

}  // namespace wp
