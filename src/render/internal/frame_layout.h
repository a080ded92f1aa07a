// Where a frame of the renderer lies (docs/architecture.md, "The renderer's passes"): the
// field's size and margin, its mapping from the canvas, the light and how far the shadow
// falls, worked out once a frame for every pass. Internal to waterpaint_render; no GL.
#pragma once

#include "model/document.h"
#include "render/water_field.h"

namespace wp {

// The field has one texel per 2x2 pixels (fill rate is the cost on a CPU rasterizer),
// and a margin around the framebuffer's area as wide as the shadow's reach and its blur,
// so that water just off screen still casts its shadow in; in steps of 8 texels, so that
// the field is not reallocated at every frame.
constexpr int kFieldDownscale = 2;
constexpr float kFieldScale = 1.0f / kFieldDownscale;  // field texels per pixel
constexpr int kMinFieldMargin = 8, kMaxFieldMargin = 256;

// Towards the light, unit length; its height above the sheet at least 0.05 of its length
// (a light at the horizon would cast an endless shadow).
struct Light {
  float x, y, z;
};
Light unitLight(const RenderSettings& rs);

// How far (canvas units) the shadow falls from the water: farther for a lower light. A
// fraction of the tallest water's height: a sessile drop's shadow reaches past its rim
// by less than its top's, and water far from a drop never shows it.
constexpr float kShadowReach = 0.45f;
float shadowReach(const Light& light, float heightCap);

// The lengths that size the splats, from the method's parameters and the render settings.
SplatSizes splatSizes(const Document& doc);

// Where this frame's field lies, and how far the shadow falls in it.
struct FrameLayout {
  int width = 0, height = 0;  // the framebuffer, pixels
  float zoom = 1;             // framebuffer pixels per canvas unit
  float heightCap = 1;        // the height large drops flatten to (SplatSizes)
  Light light{};
  // The shadow of water at p falls at p − shift (towards the light, farther for a lower
  // light): `shift` field texels, y up as the field's rows run.
  float shiftX = 0, shiftY = 0;
  int margin = 0;                       // field texels around the framebuffer's area
  int fieldWidth = 0, fieldHeight = 0;  // texels, multiples of 4
  FieldMapping map;                     // canvas to field texels
};

FrameLayout layOutFrame(const Document& doc, int width, int height, float heightCap);

// The light and the looks of the water worked out once a frame, for either backend's
// optics (WaterField::shade, surface.frag).
SurfaceLook surfaceLook(const Document& doc, const FrameLayout& f);

}  // namespace wp
