#include "shaders.h"

#include <cmath>
#include <string>

namespace bhydro::render::shaders {
namespace {

// Atmosphere, light and the display transform shared by every program. Colours are linear
// (scene colours are decoded from sRGB on the CPU); each program ends with toDisplay(), the
// tone curve, and the framebuffers are sRGB (GL_SRGB8_ALPHA8 with GL_FRAMEBUFFER_SRGB), so the
// sRGB encoding is applied exactly once, by the hardware, after composing in linear space.
// The programs that use it start with withHeader() (the version line and SAMPLES).
#define COMMON                                                                         \
  "uniform vec3 uSunDir;\n"                                                            \
  "uniform vec3 uEye;\n"                                                               \
  "uniform float uFogDensity;\n"                                                       \
  "uniform sampler2DShadow uShadowMap;\n"                                              \
  "uniform mat4 uLightViewProj;\n"                                                     \
  "uniform float uShadowTexel;\n"                                                      \
  "const vec3 kSunColor = vec3(1.0, 0.93, 0.80);\n"                                    \
  "const vec3 kHorizon = vec3(0.55, 0.68, 0.84);\n"                                    \
  "const vec3 kZenith = vec3(0.05, 0.16, 0.48);\n"                                     \
  "const vec3 kDepths = vec3(0.004, 0.035, 0.07);\n"                                   \
  /* Absorption coefficients, 1/m: pure water's absorption at 680, 550 and 450 nm (Pope & \
     Fry 1997: 0.45, 0.056, 0.015) plus the attenuation of turbid harbour water (about     \
     0.15 /m: a sea bed 4.5 m down is just visible). */                                     \
  "const vec3 kSigma = vec3(0.55, 0.2, 0.17);\n"                                       \
  /* Analytic sky: zenith-to-horizon gradient (exponent 0.3 on the elevation's sine)      \
     with a glow round the sun; the disc is added separately where it is seen directly. */ \
  "vec3 skyDome(vec3 d) {\n"                                                           \
  "  float h = clamp(d.z, 0.0, 1.0);\n"                                                \
  "  vec3 c = mix(kHorizon, kZenith, pow(h, 0.3));\n"                                 \
  "  float s = max(dot(d, uSunDir), 0.0);\n"                                           \
  "  return c + kSunColor * 0.25 * pow(s, 6.0);\n"                                     \
  "}\n"                                                                                \
  "vec3 skyColor(vec3 d) {\n"                                                          \
  "  float s = max(dot(d, uSunDir), 0.0);\n"                                           \
  "  return skyDome(d) + kSunColor * 6.0 * pow(s, 1500.0);\n"                          \
  "}\n"                                                                                \
  "vec3 applyFog(vec3 c, vec3 p) {\n"                                                  \
  "  float d = length(p - uEye);\n"                                                    \
  "  float f = 1.0 - exp(-d * uFogDensity);\n"                                         \
  "  return mix(c, kHorizon, f);\n"                                                    \
  "}\n"                                                                                \
  /* Filmic tone curve: Narkowicz's fit of the ACES reference rendering transform        \
     ("ACES Filmic Tone Mapping Curve", 2015), exposure 0.8; output linear in [0, 1]. */  \
  "vec3 toDisplay(vec3 c) {\n"                                                         \
  "  vec3 x = 0.8 * c;\n"                                                              \
  "  return clamp((x * (2.51 * x + 0.03)) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);\n" \
  "}\n"                                                                                \
  "vec3 shadowCoord(vec3 p, vec3 n) {\n"                                               \
  "  vec4 l = uLightViewProj * vec4(p + 0.04 * n, 1.0);\n"                             \
  "  return l.xyz / l.w * 0.5 + 0.5;\n"                                                \
  "}\n"                                                                                \
  /* Sun visibility from the shadow map: one bilinear depth-compare lookup, which blends four  \
     depth tests (2 x 2 percentage-closer filtering); more taps cost too much on llvmpipe,  \
     where the sea bed under the water covers half the screen. */                           \
  /* The light's projection is orthographic (ShadowMap::sunViewProjection): shadowCoord is \
     affine in p, so a program may compute it per vertex and interpolate it exactly. */      \
  "float shadowAt(vec3 s) {\n"                                                          \
  "#if SHADOWS\n"                                                                       \
  "  return s.z >= 1.0 ? 1.0 : texture(uShadowMap, s);\n"                              \
  "#else\n"                                                                            \
  "  return 1.0;\n"                                                                    \
  "#endif\n"                                                                           \
  "}\n"                                                                                \
  "float shadowFactor(vec3 p, vec3 n) {\n"                                             \
  "#if SHADOWS\n"                                                                       \
  "  return shadowAt(shadowCoord(p, n));\n"                                            \
  "#else\n"                                                                            \
  "  return 1.0;\n"                                                                    \
  "#endif\n"                                                                           \
  "}\n"                                                                                \
  /* A lit solid surface (linear colour c at p with normal n, before fog and tone curve):   \
     sun diffuse (shadowed) with a sky/sea hemisphere ambient (the normal's share of sky    \
     and of darker sea light: a cheap ambient occlusion for faces turned down) and a little \
     specular. Wet band: below uWetTop (the splash zone round the calm waterline) surfaces  \
     are darker and shinier, as wet materials are (Lekner & Dorf 1988). Used by the solids  \
     and by the water for the flat sea bed it shows (one lighting for both). */             \
  "uniform float uWetTop;  /* m, top of the wet band; <= -100: none */\n"             \
  /* Split as unlit + sunlit * (sun visibility). */                                       \
  "void solidLight(vec3 c, vec3 p, vec3 n, out vec3 unlit, out vec3 sunlit) {\n"       \
  "  vec3 v = normalize(uEye - p);\n"                                                  \
  "  if (dot(n, v) < 0.0) n = -n;\n"                                                   \
  "  float wet = 1.0 - smoothstep(uWetTop - 0.03, uWetTop + 0.03, p.z);\n"             \
  "  c *= 1.0 - 0.45 * wet;\n"                                                         \
  "  float diffuse = max(dot(n, uSunDir), 0.0);\n"                                     \
  "  vec3 ambient = mix(vec3(0.16, 0.18, 0.20), vec3(0.35, 0.42, 0.52), 0.5 + 0.5 * n.z);\n" \
  "  vec3 h = normalize(uSunDir + v);\n"                                               \
  "  float spec = pow(max(dot(n, h), 0.0), mix(40.0, 120.0, wet)) * mix(0.15, 0.5, wet) * step(1e-4, diffuse);\n" \
  "  unlit = c * ambient;\n"                                                           \
  "  sunlit = c * 0.95 * kSunColor * diffuse + kSunColor * spec;\n"                    \
  "}\n"                                                                                \
  "vec3 litSolid(vec3 c, vec3 p, vec3 n) {\n"                                          \
  "  vec3 unlit, sunlit;\n"                                                            \
  "  solidLight(c, p, n, unlit, sunlit);\n"                                            \
  "  return unlit + sunlit * shadowFactor(p, n);\n"                                    \
  "}\n"

// The solids drawn before the sea and the sky (multisampled, SAMPLES a pixel; 1: not): colour
// (linear, tone-mapped) and depth per sample, read by the water and the sky, which compose
// each pixel themselves, sample by sample (SceneRenderer::render).
#define SOLIDS                                                                         \
  "#if SAMPLES > 1\n"                                                                  \
  "uniform sampler2DMS uSolidColor;\n"                                                 \
  "uniform sampler2DMS uSolidDepth;\n"                                                 \
  "#define FETCH(t, p, s) texelFetch(t, p, s)\n"                                       \
  "#else\n"                                                                            \
  "uniform sampler2D uSolidColor;\n"                                                   \
  "uniform sampler2D uSolidDepth;\n"                                                   \
  "#define FETCH(t, p, s) texelFetch(t, p, 0)\n"                                       \
  "#endif\n"                                                                           \
  /* TWO_READS: the solids' colour read at two of a pixel's samples, the first and the last \
     a solid covers (their depth says which), and their mean used for every solid sample,  \
     instead of a read (and an sRGB decode) per sample; exact wherever the solid samples of \
     a pixel have one colour, or two in equal shares (an edge between two solids halves a  \
     pixel); the cover itself (solid or not, in front of the water or under it) stays per  \
     sample. */                                                                          \
  "#if SAMPLES > 1 && TWO_READS\n"                                                      \
  "vec3 solidColour(ivec2 px, float depth[SAMPLES]) {\n"                               \
  "  int first = 0, last = 0;\n"                                                        \
  "  for (int s = SAMPLES - 1; s >= 0; --s) if (depth[s] < 1.0) first = s;\n"          \
  "  for (int s = 0; s < SAMPLES; ++s) if (depth[s] < 1.0) last = s;\n"                \
  "  return 0.5 * (FETCH(uSolidColor, px, first).rgb + FETCH(uSolidColor, px, last).rgb);\n" \
  "}\n"                                                                                \
  "#define SOLID_COLOUR(px, depth, s) solid_mean\n"                                     \
  "#else\n"                                                                            \
  "#define SOLID_COLOUR(px, depth, s) FETCH(uSolidColor, px, s).rgb\n"                \
  "#endif\n"

}  // namespace

// A full-screen triangle; each pixel's view ray through the point it shows on the far plane.
// On the far plane of a perspective projection clip w is the far distance for every point, so
// the world point is affine in the screen position: computed at the three vertices and
// interpolated, it is exact (no inverse view-projection per pixel).
const char* const kSkyVertex = R"(#version 330 core
uniform mat4 uInvViewProj;
out vec3 vFar;
void main() {
  vec2 p = vec2(float((gl_VertexID << 1) & 2), float(gl_VertexID & 2)) * 2.0 - 1.0;
  vec4 far = uInvViewProj * vec4(p, 1.0, 1.0);
  vFar = far.xyz / far.w;
  gl_Position = vec4(p, 1.0, 1.0);  // the far plane: depth 1, drawn where depth is still clear
})";

// Drawn where the water left the pixel empty; composes the solids' samples over the sky.
const char* const kSkyFragment = COMMON SOLIDS R"(
in vec3 vFar;
out vec4 fragColor;
void main() {
  vec3 d = normalize(vFar - uEye);
  // Below the horizon only the water's depths can be seen (through the partly transparent
  // surface): dark water, fading into the horizon haze at grazing angles.
  vec3 c = toDisplay(d.z >= 0.0 ? skyColor(d) : mix(kDepths, kHorizon, exp(d.z * 25.0)));
  // Each sample: the solid drawn there, or the sky (the multisample resolve, done here).
  ivec2 px = ivec2(gl_FragCoord.xy);
  float depth[SAMPLES];
  for (int s = 0; s < SAMPLES; ++s) depth[s] = FETCH(uSolidDepth, px, s).r;
#if SAMPLES > 1 && TWO_READS
  vec3 solid_mean = solidColour(px, depth);
#endif
  vec3 sum = vec3(0.0);
  for (int s = 0; s < SAMPLES; ++s) sum += depth[s] < 1.0 ? SOLID_COLOUR(px, depth, s) : c;
  fragColor = vec4(sum / float(SAMPLES), 1.0);
})";

// Water. Per vertex: position, the normal of the simulated waves (from the grid), the foam, the
// fog, and what varies slowly over the surface: the reflected sky and the absorption down to a
// flat sea bed along the refracted view ray (each vertex is a few pixels apart; on a software
// rasteriser every per-pixel instruction counts). Per fragment: render-only detail waves, the
// Fresnel factor, the sun's glitter, the absorption down to the solid or the sea bed beneath,
// foam. Each pixel is composed here, sample by sample, from the solids drawn before:
//   pixel = colour + beneath * transmittance (per channel),
// so that what lies under the surface (hulls, the sea bed) is seen through water that absorbs
// red first (Beer-Lambert), and never through foam; a solid in front of the water is kept. The
// water itself is shaded once a pixel and drawn without multisampling: on llvmpipe every
// sample written costs about as much as a pixel shaded (docs/performance-render.md).
const char* const kWaterVertex = COMMON R"(
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aFoam;
uniform mat4 uViewProj;
uniform float uSeabedDepth;   // m below calm water of a flat sea bed, or a large number
uniform float uClarity;       // multiplies the absorption (1: sea water; less: clearer)
out vec3 vPos;
out vec3 vNormal;
out float vFoam;
out float vFog;
out vec3 vSky;                // sky reflected by the simulated waves' normal
out vec3 vTransmit;           // transmittance down to a flat sea bed
out vec3 vShadow;             // the surface's shadow-map coordinates (affine: exact per vertex)
#if BED
uniform float uBedZ;          // m, the flat sea bed (BED)
uniform vec3 uBedColor;       // linear
#if SHADOWS
out vec3 vBedUnlit;           // its light (solidLight) without and with the sun
out vec3 vBedSunlit;
out float vBedFog;
out vec3 vBedShadow;          // its shadow-map coordinates (affine: exact per vertex)
#else
out vec3 vBed;                // its display colour: lit, fogged, tone-mapped
#endif
out vec3 vBedTransmit;        // transmittance down to it (at SCENE_DEPTH along the straight ray)
#endif
void main() {
  vPos = aPos;
  vNormal = aNormal;
  vFoam = aFoam;
  vec3 v = normalize(uEye - aPos);
  vec3 n = normalize(aNormal);
  if (dot(n, v) < 0.0) n = -n;
  vFog = 1.0 - exp(-length(uEye - aPos) * uFogDensity);
  vec3 r = reflect(-v, n);
  r.z = abs(r.z);
  vSky = skyDome(r);
  // Refraction into the water body: the view ray bends towards the normal (Snell, n = 1.33);
  // Beer-Lambert along it, exp(-sigma d) per channel.
  vec3 rd = refract(-v, n, 0.7519);
  vTransmit = exp(-kSigma * uClarity * max(0.0, (aPos.z + uSeabedDepth) / max(-rd.z, 0.05)));
  vShadow = shadowCoord(aPos, vec3(0.0, 0.0, 1.0));
#if BED
  // The bed varies slowly over the surface (vertices are a few pixels apart): its light, fog and
  // absorption per vertex, its shadow per pixel; without shadows all of its colour per vertex.
  // (v points to the eye: the ray goes down, -v.)
  vec3 bedPoint = aPos - v * ((aPos.z - uBedZ) / max(v.z, 1e-4));
  vec3 bedUnlit, bedSunlit;
  solidLight(uBedColor, bedPoint, vec3(0.0, 0.0, 1.0), bedUnlit, bedSunlit);
  float bedFog = 1.0 - exp(-length(bedPoint - uEye) * uFogDensity);
#if SHADOWS
  vBedUnlit = bedUnlit;
  vBedSunlit = bedSunlit;
  vBedFog = bedFog;
  vBedShadow = shadowCoord(bedPoint, vec3(0.0, 0.0, 1.0));
#else
  vBed = toDisplay(mix(bedUnlit + bedSunlit, kHorizon, bedFog));
#endif
  vBedTransmit = vTransmit;
#if SCENE_DEPTH
  vBedTransmit = max(vBedTransmit, exp(-kSigma * uClarity * length(bedPoint - aPos)));
#endif
#endif
  gl_Position = uViewProj * vec4(aPos, 1.0);
})";

const char* const kWaterFragment = COMMON SOLIDS R"(
uniform float uClarity;       // multiplies the absorption (1: sea water; less: clearer)
uniform float uPixelAngle;    // rad per pixel (vertical field of view / height)
// The reciprocal view depth of window depth d is uInvDepth.x - d uInvDepth.y (1/n and
// 1/n - 1/f of the perspective projection), 1/m.
uniform vec2 uInvDepth;
uniform float uTime;          // s (the foam's ripples)
in vec3 vPos;
in vec3 vNormal;
in float vFoam;
in float vFog;
in vec3 vSky;
in vec3 vTransmit;
in vec3 vShadow;
#if BED
#if SHADOWS
in vec3 vBedUnlit;
in vec3 vBedSunlit;
in float vBedFog;
in vec3 vBedShadow;
#else
in vec3 vBed;
#endif
in vec3 vBedTransmit;
#endif
out vec4 fragColor;

// Render-only detail: six short gravity waves that the physics never sees (shaders::
// detailWaves: 0.4 to 4.2 m, steepness a k = 0.09 each, in a fan about the main direction,
// w^2 = g k; their mean square slope, sum (a k)^2 / 2 = 0.024, is about Cox & Munk's (1954) for a
// 5 m/s wind). Per wave (set each frame on the CPU): uDetailWave = (k dir, phase at this frame,
// wavelength / 8), uDetailSlope = a k dir. A component shorter than about eight pixels' footprint
// is not drawn (it would alias) but kept as microfacet roughness.
// sin(x) within 1.1e-3 (1.3e-3 at |x| = 3000 in single precision): x reduced to one period, u = x / 2 pi in [-1/2, 1/2), the
// parabola 8 u - 16 u |u| (exact at 0, +-1/4, +-1/2), refined by y + 0.225 (y |y| - y) (the
// classic parabolic fit). A dozen vector instructions against llvmpipe's sin(), a polynomial
// with a careful range reduction several times as long; the water takes nine sines a pixel
// (six detail waves, three foam ripples) whose errors of 0.1 % of an amplitude are not seen.
float fastSin(float x) {
  float u = x * 0.15915494;
  u -= floor(u + 0.5);
  float y = 8.0 * u - 16.0 * u * abs(u);
  return y + 0.225 * (y * abs(y) - y);
}

const int kDetailWaves = 6;
const float kDetailSteepness = 0.09;
uniform vec4 uDetailWave[kDetailWaves];
uniform vec2 uDetailSlope[kDetailWaves];
vec3 detailSlope(vec2 p, float footprint) {
  vec2 slope = vec2(0.0);
  float resolved = 0.0;
  float per_footprint = 1.0 / footprint;
  for (int i = 0; i < kDetailWaves; ++i) {
    vec4 wave = uDetailWave[i];
    float fade = clamp(wave.w * per_footprint - 1.0, 0.0, 1.0);
    // eta_i = a cos(k dir.p - w t + phase_i): slope = -a k dir sin(...)
    slope -= fade * uDetailSlope[i] * fastSin(dot(wave.xy, p) + wave.z);
    resolved += fade;
  }
  return vec3(slope, (float(kDetailWaves) - resolved) * 0.5 * kDetailSteepness * kDetailSteepness);
}

// GGX (Trowbridge-Reitz) normal distribution (Walter et al. 2007, eq. 33), alpha^2 = a2.
float ggx(float nh, float a2) {
  float d = nh * nh * (a2 - 1.0) + 1.0;
  return a2 / (3.14159265 * d * d);
}

void main() {
  vec3 toEye = uEye - vPos;
  float dist = length(toEye);
  vec3 v = toEye / dist;
  vec3 n = normalize(vNormal);
  if (dot(n, v) < 0.0) n = -n;
  // Roughness: the unresolved slope variance of the grid's own waves plus that of the detail.
  float a2 = 0.0025;
  // What one pixel covers on the water, m, stretched by the view's incidence.
  float footprint = dist * uPixelAngle / max(v.z, 0.12);
#if DETAIL
  vec3 d = detailSlope(vPos.xy, footprint);
  n = normalize(n + vec3(d.xy, 0.0));
  if (dot(n, v) < 0.02) n = normalize(n + (0.02 - dot(n, v)) * v);
  a2 += d.z;
#else
  a2 += 0.02;
#endif
  float nv = max(dot(n, v), 1e-3);
  // Schlick (1994) to the Fresnel reflectance of water, F0 = ((1.33 - 1) / (1.33 + 1))^2 = 0.02.
  float m = 1.0 - nv;
  float m2 = m * m;
  float F = 0.02 + 0.98 * m2 * m2 * m;
  float lit = shadowAt(vShadow);
  // Sun glitter: microfacet specular D F / (4 n.v) with the sun's irradiance (Cook-Torrance, G ~ 1).
  vec3 h = normalize(uSunDir + v);
  float nh = max(dot(n, h), 0.0);
  float vh = max(dot(v, h), 0.0);
  float mh = 1.0 - vh;
  float mh2 = mh * mh;
  float Fh = 0.02 + 0.98 * mh2 * mh2 * mh;
  float nl = max(dot(n, uSunDir), 0.0);
  vec3 glitter = kSunColor * 3.0 * lit * ggx(nh, a2) * Fh * step(0.0, nl) / (4.0 * nv);
  // What lies beneath, sample by sample: the solids drawn before (their depth tells which
  // samples lie under this water and which in front of it), else the flat sea bed where the
  // straight view ray meets it, else the dark depths.
  ivec2 px = ivec2(gl_FragCoord.xy);
  float solidDepth[SAMPLES];
  float behindDepth = 1.0;  // the first sample whose solid lies under the water
  for (int s = 0; s < SAMPLES; ++s) {
    solidDepth[s] = FETCH(uSolidDepth, px, s).r;
    if (solidDepth[s] >= gl_FragCoord.z && solidDepth[s] < behindDepth && behindDepth >= 1.0)
      behindDepth = solidDepth[s];
  }
#if BED
#if SHADOWS
  vec3 bed = toDisplay(mix(vBedUnlit + vBedSunlit * shadowAt(vBedShadow), kHorizon, vBedFog));
#else
  vec3 bed = vBed;
#endif
  vec3 Tbed = vBedTransmit;
#else
  vec3 bed = toDisplay(kDepths);
  vec3 Tbed = vTransmit;
#endif
  // Absorption down to what lies beneath: a flat sea bed (per vertex) or, at kHigh, the solid
  // (the first sample under water) or the bed, whichever is nearer, along the straight ray.
  vec3 T = vTransmit;
#if SCENE_DEPTH
  if (behindDepth < 1.0) {
    // The solid and the water lie on this pixel's ray from the eye: their distances are in the
    // ratio of their view depths, so the water path is dist (z_solid / z_water - 1).
    float path = dist * ((uInvDepth.x - gl_FragCoord.z * uInvDepth.y) / (uInvDepth.x - behindDepth * uInvDepth.y) - 1.0);
    T = max(T, exp(-kSigma * uClarity * max(path, 0.0)));
  }
#endif
  // The surface's colour is linear in the transmittance T down to what lies beneath:
  //   colour = A + B T, transmit = keep T (before the tone curve).
  // Light scattered back up by the water body: the deep colour, lit by sun and sky.
  vec3 scatter = vec3(0.012, 0.10, 0.13) * (0.35 + 0.65 * max(uSunDir.z, 0.0) * lit);
  vec3 A = F * vSky + glitter + (1.0 - F) * scatter;
  vec3 B = -(1.0 - F) * scatter;
  float keep = 1.0 - F;
  // Foam: white water, broken into streaks and patches by three slow ripples at odd angles and
  // scales (2.9, 1.9, 1.15 m); the more foam, the more of the pattern is covered. Where a pixel
  // is too coarse for the pattern it is replaced by its mean cover.
  // Without FOAM_STREAKS (low) the foam is a plain white cover where it is thick, without the
  // streaks: they were 17 % of a low frame (docs/performance-render.md).
  if (vFoam > 0.0) {
#if FOAM_STREAKS
    vec2 p = vPos.xy;
    float pattern = (fastSin(dot(p, vec2(2.0, 0.9)) + 0.6 * uTime) + fastSin(dot(p, vec2(-1.1, 3.1)) - 0.4 * uTime) +
                     fastSin(dot(p, vec2(4.6, -2.9)) + 0.9 * uTime)) / 6.0 + 0.5;
    float patterned = smoothstep(1.0 - vFoam, 1.25 - 0.8 * vFoam, pattern) * min(1.0, 2.5 * vFoam);
    float resolved = clamp(1.15 / (6.0 * footprint) - 0.5, 0.0, 1.0);
    float cover = mix(0.8 * vFoam, patterned, resolved);
#else
    float cover = 0.85 * smoothstep(0.3, 0.6, vFoam);  // white where the foam is thick, an edge, no streaks
#endif
    vec3 foam = vec3(0.85) * (0.45 * (0.5 + 0.5 * n.z) + 0.8 * kSunColor * nl * lit);
    A = mix(A, foam, cover);
    B *= 1.0 - cover;
    keep *= 1.0 - cover;
  }
  A = mix(A, kHorizon, vFog);
  B *= 1.0 - vFog;
  keep *= 1.0 - vFog;
  // Each sample: the solid in front of the water, or the water over what lies beneath,
  //   display = toDisplay(A + B T) + beneath * keep T
  // (per channel, in linear display values: what blending did before; the multisample resolve
  // is done here too).
  vec3 overSolid = toDisplay(A + B * T);
  vec3 overBed = toDisplay(A + B * Tbed) + bed * keep * Tbed;
#if SAMPLES > 1 && TWO_READS
  vec3 solid_mean = solidColour(px, solidDepth);
#endif
  vec3 sum = vec3(0.0);
  for (int s = 0; s < SAMPLES; ++s) {
    if (solidDepth[s] >= 1.0) {
      sum += overBed;
    } else {
      vec3 solid = SOLID_COLOUR(px, solidDepth, s);
      sum += solidDepth[s] < gl_FragCoord.z ? solid : overSolid + solid * keep * T;
    }
  }
  fragColor = vec4(sum / float(SAMPLES), 1.0);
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

// Solids: litSolid() (COMMON: sun, shadow, hemisphere ambient, specular, the wet band).
// Under water they are not tinted: the water drawn after them absorbs along the view ray.
// uUnlit draws colour as is (the pressure view's scale, the waterline).
// uTransparency (0 unless set: opaque) lets the compartment water be drawn see-through.
const char* const kSolidFragment = COMMON R"(
uniform int uUnlit;
uniform float uTransparency;
in vec3 vPos;
in vec3 vNormal;
in vec3 vColor;
out vec4 fragColor;
void main() {
  vec3 c = uUnlit == 0 ? litSolid(vColor, vPos, normalize(vNormal)) : vColor;
  c = applyFog(c, vPos);
  // Unlit colours (the pressure scale's waterline) are shown as given, like the legend.
  fragColor = vec4(uUnlit != 0 ? c : toDisplay(c), 1.0 - uTransparency);
})";

// Splash droplets: point sprites sized by their diameter and distance, round, fading with age.
const char* const kSprayVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
layout(location = 1) in vec2 aSizeFade;   // diameter m, opacity
uniform mat4 uViewProj;
uniform vec3 uEye;
uniform float uFocalPixels;               // pixels per radian at the screen centre
out float vFade;
void main() {
  vFade = aSizeFade.y;
  gl_Position = uViewProj * vec4(aPos, 1.0);
  gl_PointSize = clamp(uFocalPixels * aSizeFade.x / max(length(aPos - uEye), 0.1), 1.0, 48.0);
})";

const char* const kSprayFragment = COMMON R"(
in float vFade;
out vec4 fragColor;
void main() {
  vec2 q = 2.0 * gl_PointCoord - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  vec3 c = vec3(0.9) * (0.55 + 0.6 * kSunColor * max(uSunDir.z, 0.0));
  fragColor = vec4(toDisplay(c), vFade * (1.0 - r2));
})";

// Depth only (the shadow map; the solids' depth under the spray): position through uModel and
// uViewProj, no colour.
const char* const kDepthVertex = R"(#version 330 core
layout(location = 0) in vec3 aPos;
uniform mat4 uModel;
uniform mat4 uViewProj;
void main() { gl_Position = uViewProj * uModel * vec4(aPos, 1.0); })";

const char* const kDepthFragment = R"(#version 330 core
void main() {})";

std::array<DetailWave, kDetailWaveCount> detailWaves(double wind_x, double wind_y, double t) {
  // Angles of the fan about the wind, rad; steepness a k of each wave.
  constexpr double kAngles[kDetailWaveCount] = {0.0, 0.62, -0.48, 1.1, -0.95, 0.3};
  constexpr double kSteepness = 0.09, kTwoPi = 6.283185307179586, kG = 9.81;
  std::array<DetailWave, kDetailWaveCount> waves;
  double lambda = 0.4;
  for (int i = 0; i < kDetailWaveCount; ++i, lambda *= 1.6) {
    const double c = std::cos(kAngles[i]), s = std::sin(kAngles[i]);
    const double dx = wind_x * c - wind_y * s, dy = wind_x * s + wind_y * c;
    const double k = kTwoPi / lambda, omega = std::sqrt(kG * k);
    DetailWave& w = waves[std::size_t(i)];
    w.k_dir[0] = float(k * dx);
    w.k_dir[1] = float(k * dy);
    // Wrapped so that the float phase keeps its precision however long the clip.
    w.phase = float(std::remainder(1.7 * i - omega * t, kTwoPi));
    w.fade_length = float(lambda / 8.0);
    w.slope[0] = float(kSteepness * dx);
    w.slope[1] = float(kSteepness * dy);
  }
  return waves;
}

std::string withHeader(const char* source, const ProgramOptions& o) {
  auto define = [](const char* name, int value) { return std::string("#define ") + name + " " + std::to_string(value) + "\n"; };
  return "#version 330 core\n" + define("SAMPLES", o.samples < 1 ? 1 : o.samples) + define("SHADOWS", o.shadows) +
         define("DETAIL", o.detail) + define("SCENE_DEPTH", o.scene_depth) + define("BED", o.bed) +
         define("TWO_READS", o.two_colour_reads) + define("FOAM_STREAKS", o.foam_streaks) + source;
}

}  // namespace bhydro::render::shaders
