#include "shaders.h"

#include <string>

namespace bhydro::render::shaders {
namespace {

// Atmosphere and light shared by every program. Colours are linear; the fragment shaders
// convert to display values at the end with a gamma of 2 (a square root: on a software
// rasteriser every transcendental per pixel counts).
#define COMMON                                                                         \
  "#version 330 core\n"                                                                \
  "uniform vec3 uSunDir;\n"                                                            \
  "uniform vec3 uEye;\n"                                                               \
  "uniform float uFogDensity;\n"                                                       \
  "const vec3 kSunColor = vec3(1.0, 0.93, 0.80);\n"                                    \
  "const vec3 kHorizon = vec3(0.55, 0.68, 0.84);\n"                                    \
  "const vec3 kZenith = vec3(0.05, 0.16, 0.48);\n"                                     \
  "vec3 skyColor(vec3 d) {\n"                                                          \
  "  float h = clamp(d.z, 0.0, 1.0);\n"                                                \
  "  vec3 c = mix(kHorizon, kZenith, pow(h, 0.3));\n"                                 \
  "  float s = max(dot(d, uSunDir), 0.0);\n"                                           \
  "  c += kSunColor * (0.25 * pow(s, 6.0) + 6.0 * pow(s, 1500.0));\n"                  \
  "  return c;\n"                                                                      \
  "}\n"                                                                                \
  "vec3 applyFog(vec3 c, vec3 p) {\n"                                                  \
  "  float d = length(p - uEye);\n"                                                    \
  "  float f = 1.0 - exp(-d * uFogDensity);\n"                                         \
  "  return mix(c, kHorizon, f);\n"                                                    \
  "}\n"                                                                                \
  "vec3 toDisplay(vec3 c) { return sqrt(c / (1.0 + 0.15 * c)); }\n"

}  // namespace

// A full-screen triangle; each pixel's view ray from the inverse view-projection.
const char* const kSkyVertex = R"(#version 330 core
out vec2 vNdc;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vNdc = p;
  gl_Position = vec4(p, 1.0, 1.0);  // the far plane: depth 1, drawn where depth is still clear
})";

const char* const kSkyFragment = COMMON R"(
uniform mat4 uInvViewProj;
in vec2 vNdc;
out vec4 fragColor;
void main() {
  vec4 far = uInvViewProj * vec4(vNdc, 1.0, 1.0);
  vec3 d = normalize(far.xyz / far.w - uEye);
  // Below the horizon only the water's depths can be seen (through the partly transparent
  // surface): dark water, fading into the horizon haze at grazing angles.
  vec3 c = d.z >= 0.0 ? skyColor(d) : mix(vec3(0.004, 0.035, 0.07), kHorizon, exp(d.z * 25.0));
  fragColor = vec4(toDisplay(c), 1.0);
})";

// Water. The grid has a vertex every ~6 pixels, so everything that varies slowly over the
// surface is computed per vertex: the Fresnel term (Schlick, n = 1.33), the reflected sky, the
// colour of the water body (lighter on crests and over a shallow sea bed), the fog. The
// fragment shader adds only the sun's glitter, which needs the per-pixel normal.
const char* const kWaterVertex = COMMON R"(
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
uniform mat4 uViewProj;
uniform float uSeabedDepth;   // m below calm water, or a large number
uniform float uAlpha;         // opacity looking straight down
out vec3 vPos;
out vec3 vNormal;
out vec3 vColor;              // water body and sky reflection, before fog
out vec2 vFogAlpha;           // fog factor, opacity
void main() {
  vPos = aPos;
  vNormal = aNormal;
  vec3 n = normalize(aNormal);
  vec3 v = normalize(uEye - aPos);
  if (dot(n, v) < 0.0) n = -n;
  float cosT = clamp(dot(n, v), 0.0, 1.0);
  float m = 1.0 - cosT;
  float m2 = m * m;
  float F = 0.02 + 0.98 * m2 * m2 * m;
  vec3 r = reflect(-v, n);
  r.z = abs(r.z);
  vec3 sky = skyColor(r);
  vec3 deep = vec3(0.005, 0.045, 0.085);
  vec3 shallow = vec3(0.03, 0.22, 0.24);
  float crest = clamp(0.5 + 0.35 * aPos.z, 0.0, 1.0);
  float shoal = exp(-uSeabedDepth / 6.0);
  vec3 body = mix(deep, shallow, clamp(0.35 * crest + shoal, 0.0, 1.0));
  body *= 0.6 + 0.6 * max(dot(n, uSunDir), 0.0);
  vColor = mix(body, sky, F);
  float dist = length(uEye - aPos);
  vFogAlpha = vec2(1.0 - exp(-dist * uFogDensity), mix(uAlpha, 1.0, max(F, clamp(dist / 250.0, 0.0, 1.0))));
  gl_Position = uViewProj * vec4(aPos, 1.0);
})";

const char* const kWaterFragment = COMMON R"(
in vec3 vPos;
in vec3 vNormal;
in vec3 vColor;
in vec2 vFogAlpha;
out vec4 fragColor;
void main() {
  vec3 n = normalize(vNormal);
  vec3 v = normalize(uEye - vPos);
  if (dot(n, v) < 0.0) n = -n;
  vec3 r = reflect(-v, n);
  vec3 c = vColor + kSunColor * 1.2 * pow(max(dot(r, uSunDir), 0.0), 180.0);
  c = mix(c, kHorizon, vFogAlpha.x);
  fragColor = vec4(toDisplay(c), vFogAlpha.y);
})";

const char* const kSolidVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in vec3 aColor;
uniform mat4 uModel;
uniform mat4 uViewProj;
out vec3 vPos;
out vec3 vNormal;
out vec3 vColor;
void main() {
  vec4 w = uModel * vec4(aPos, 1.0);
  vPos = w.xyz;
  vNormal = mat3(uModel) * aNormal;
  vColor = aColor;
  gl_Position = uViewProj * w;
})";

// Solids: sun diffuse with a sky/sea hemisphere ambient and a little specular. Below the calm
// waterline the colour fades to the water's with depth (the water drawn over it is partly
// transparent). uUnlit draws colour as is (the pressure view's scale, the waterline).
// uTransparency (0 unless set: opaque) lets the compartment water be drawn see-through.
const char* const kSolidFragment = COMMON R"(
uniform int uUnlit;
uniform int uUnderwaterTint;
uniform float uTransparency;
in vec3 vPos;
in vec3 vNormal;
in vec3 vColor;
out vec4 fragColor;
void main() {
  vec3 c = vColor;
  if (uUnlit == 0) {
    vec3 n = normalize(vNormal);
    vec3 v = normalize(uEye - vPos);
    if (dot(n, v) < 0.0) n = -n;
    float diffuse = max(dot(n, uSunDir), 0.0);
    vec3 ambient = mix(vec3(0.20, 0.22, 0.24), vec3(0.35, 0.42, 0.52), 0.5 + 0.5 * n.z);
    vec3 h = normalize(uSunDir + v);
    float spec = pow(max(dot(n, h), 0.0), 40.0) * 0.15;
    c = c * (ambient + 0.95 * kSunColor * diffuse) + kSunColor * spec;
  }
  if (uUnderwaterTint != 0 && vPos.z < 0.0) {
    float k = 1.0 - exp(vPos.z * 0.45);
    c = mix(c, vec3(0.004, 0.035, 0.07), k);  // towards the colour of the depths (sky shader)
  }
  c = applyFog(c, vPos);
  fragColor = vec4(toDisplay(c), 1.0 - uTransparency);
})";

}  // namespace bhydro::render::shaders
