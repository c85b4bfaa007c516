#pragma once
// GLSL 3.30 sources of the fluid look (fluid_pass.hpp; docs/rendering.md, "The liquid's
// look"). Private to engine/render.
#include <string>

namespace pourlab::render {

/// Eye-space depth beyond anything drawn: what the depth target is cleared to, and what marks
/// a texel no particle covers.
inline constexpr float kFluidFar = 1.0e4f;

// The particles as sphere splats: their nearest eye-space depth (blended with GL_MIN), and
// their thickness along the view ray weighted by kind colour (blended additively).
extern const char* const kFluidSplatVertex;
extern const char* const kFluidDepthFragment;
extern const char* const kFluidThicknessFragment;
// A full-screen triangle (no attributes), for the passes over the fluid's targets.
extern const char* const kFluidScreenVertex;
// One direction of the separable bilateral filter of the splats' depth.
extern const char* const kFluidSmoothFragment;
// Eye-space normals and depth from the smoothed depth, premultiplied by coverage.
extern const char* const kFluidNormalFragment;
// The stream composited over the frame: Fresnel, reflection, refraction, absorption.
std::string fluid_composite_fragment();
// The resting liquid's surface in the same material (kLitVertex's outputs).
std::string liquid_surface_fragment();

}  // namespace pourlab::render
