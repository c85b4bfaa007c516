#pragma once
// The renderer's GLSL 3.30 core programs and the helper that builds them. Private.
#include <string>

#include "render/gl_api.hpp"

namespace pourlab::render {

/// Compiles and links a program with attribute locations bound in order (a_0, a_1, ...
/// as named in `attributes`); throws RenderError with the driver's log on failure.
GLuint build_program(const Gl& gl, const char* name, const char* vertex, const char* fragment,
                     std::initializer_list<const char*> attributes);

// The sets' procedural materials (set_shaders.cpp): GLSL functions, no version line.
extern const char* const kSetMaterials;
// A set's boxes: lit per vertex, each pixel its part's material (set_shaders.cpp).
extern const char* const kSetVertex;
std::string set_fragment();
// Lit opaque triangles: liquid, rims, marks, taps.
extern const char* const kLitVertex;
std::string lit_fragment();
// Rims and marks: eye-facing ribbons shaded as tubes, edges antialiased (kLitVertex); the
// same lighting as lit_fragment.
std::string line_fragment();
// Translucent vessel walls, lit per vertex.
extern const char* const kGlassVertex;
extern const char* const kGlassFragment;
// The floor; darkened by the blurred shadow mask when `shadowed`.
extern const char* const kFloorVertex;
std::string floor_fragment(bool shadowed);
// Shadow casters projected along the light onto the floor, into the mask's floor square.
extern const char* const kShadowVertex;
extern const char* const kShadowFragment;
// Separable Gaussian blur of the mask (soft shadows).
extern const char* const kBlurVertex;
extern const char* const kBlurFragment;
// Particles as shaded sphere sprites.
extern const char* const kParticleVertex;
extern const char* const kParticleFragment;
// HUD and labels in window pixels, textured from the font atlas.
extern const char* const kHudVertex;
extern const char* const kHudFragment;

}  // namespace pourlab::render
