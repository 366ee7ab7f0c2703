// GLSL ES 3.00 sources (three.js RawShaderMaterial, glslVersion GLSL3).
//
// Strands arrive as control points only (one float texture per cluster); the vertex shader
// evaluates the Catmull-Rom spline between them (the same curve as core/strands/tessellate.ts)
// and expands it into a camera-facing ribbon, so display tessellation costs no memory or upload.
import { STRAND_WIDTH } from '../core/hair/strand-width.ts';

/** A number as a GLSL float literal. */
const glf = (x: number): string => (Number.isInteger(x) ? x.toFixed(1) : String(x));
const W = STRAND_WIDTH;

/**
 * Taps of the head's soft shadow filter on the unit disc: a Vogel spiral (golden-angle steps,
 * radius sqrt(i / n)), whose taps spread evenly along every direction, so that with each tap
 * bilinear the penumbra is a smooth ramp rather than a few visible bands.
 */
const DISC_TAPS = 16;
const DISC_GLSL = `const int DISC_TAPS = ${DISC_TAPS};
const vec2 DISC[${DISC_TAPS}] = vec2[${DISC_TAPS}](${Array.from({ length: DISC_TAPS }, (_, i) => {
  const r = Math.sqrt((i + 0.5) / DISC_TAPS),
    a = i * 2.399963;
  return `vec2(${(r * Math.cos(a)).toFixed(4)}, ${(r * Math.sin(a)).toFixed(4)})`;
}).join(', ')});`;

/**
 * Deep opacity map lookup (Yuksel and Keyser 2008): 4 layers behind the first hair from the light.
 * Every lookup blends the depth tests of the four nearest texels bilinearly (a depth map cannot
 * be filtered), so a shadow edge is continuous instead of following the texel grid.
 */
export const SHADOW_LOOKUP = /* glsl */ `
uniform sampler2D uDepthMap;
uniform sampler2D uOpacityMap;
uniform mat4 uLightViewProj;
uniform vec4 uLayers;      // layer ends in cm past the first occluder
uniform float uDepthRange; // light camera far - near, cm
uniform float uKappa;      // opacity -> attenuation
uniform float uShadowOn;
uniform vec3 uLightX;      // light-space axes in world (unit)
uniform vec3 uLightY;
uniform vec2 uMapCm;       // the map's extent along them, cm
uniform float uSoftCm;     // head shadow filter radius, cm

float layerOpacity(vec4 o, float dd) {
  if (dd <= 0.0) return 0.0;
  if (dd < uLayers.x) return o.x * dd / uLayers.x;
  if (dd < uLayers.y) return mix(o.x, o.y, (dd - uLayers.x) / (uLayers.y - uLayers.x));
  if (dd < uLayers.z) return mix(o.y, o.z, (dd - uLayers.y) / (uLayers.z - uLayers.y));
  if (dd < uLayers.w) return mix(o.z, o.w, (dd - uLayers.z) / (uLayers.w - uLayers.z));
  return o.w;
}
// Transmittance behind depth texel t for a receiver at map depth z (0..1), moved towards the light
// by bias cm, with the layer opacities o.
float texelTrans(ivec2 t, ivec2 last, float z, float bias, vec4 o) {
  float dd = (z - texelFetch(uDepthMap, clamp(t, ivec2(0), last), 0).r) * uDepthRange - bias;
  return dd <= 0.0 ? 1.0 : exp(-uKappa * layerOpacity(o, dd));
}
// Bilinear blend of the depth tests of the four texels around uv (the opacity layers are smooth
// already: one filtered sample serves all four).
float bilinearTrans(vec2 uv, float z, float bias) {
  if (uv.x <= 0.0 || uv.y <= 0.0 || uv.x >= 1.0 || uv.y >= 1.0) return 1.0;
  ivec2 size = textureSize(uDepthMap, 0);
  vec2 p = uv * vec2(size) - 0.5;
  vec2 f = fract(p);
  ivec2 i = ivec2(floor(p)), last = size - 1;
  vec4 o = texture(uOpacityMap, uv);
  float a = texelTrans(i, last, z, bias, o), b = texelTrans(i + ivec2(1, 0), last, z, bias, o);
  float c = texelTrans(i + ivec2(0, 1), last, z, bias, o), d = texelTrans(i + ivec2(1, 1), last, z, bias, o);
  return mix(mix(a, b, f.x), mix(c, d, f.x), f.y);
}
vec3 lightCoord(vec3 world) {
  vec4 lc = uLightViewProj * vec4(world, 1.0);
  return (lc.xyz / lc.w) * 0.5 + 0.5; // orthographic: w = 1
}
// Hair opacity between a point and the outside of the hair towards the key light, from one
// filtered sample; capped, so that hair behind the head is not taken for the inside of a bun.
// The depth map is blended over the four nearest texels, as in bilinearTrans: a nearest lookup
// would show its texels as blocks.
float texelOpacity(ivec2 t, ivec2 last, float z, vec4 o) {
  float dd = (z - texelFetch(uDepthMap, clamp(t, ivec2(0), last), 0).r) * uDepthRange - 0.08;
  return layerOpacity(o, dd);
}
float hairDepthOpacity(vec3 world) {
  if (uShadowOn < 0.5) return 0.0;
  vec3 c = lightCoord(world);
  if (c.x <= 0.0 || c.y <= 0.0 || c.x >= 1.0 || c.y >= 1.0) return 0.0;
  ivec2 size = textureSize(uDepthMap, 0);
  vec2 p = c.xy * vec2(size) - 0.5;
  vec2 f = fract(p);
  ivec2 i = ivec2(floor(p)), last = size - 1;
  vec4 o = texture(uOpacityMap, c.xy);
  float a = texelOpacity(i, last, c.z, o), b = texelOpacity(i + ivec2(1, 0), last, c.z, o);
  float d = texelOpacity(i + ivec2(0, 1), last, c.z, o), e = texelOpacity(i + ivec2(1, 1), last, c.z, o);
  return min(mix(mix(a, b, f.x), mix(d, e, f.x), f.y), 6.0);
}
float transmittance(vec3 world) {
  if (uShadowOn < 0.5) return 1.0;
  vec3 c = lightCoord(world);
  return bilinearTrans(c.xy, c.z, 0.08);
}
${DISC_GLSL}
/**
 * Soft shadow for a surface point with normal N (ndl = N.L): percentage-closer filtering over a
 * 16-tap disc of radius uSoftCm in the light's plane. Each tap's receiver depth follows the
 * surface's own tangent plane (receiver-plane bias), the lookup starts a texel off the surface
 * along N (normal offset) and a slope-scaled bias covers the bilinear texels, so a smooth surface
 * does not shadow itself in stripes at grazing light.
 */
float transmittanceSoft(vec3 world, vec3 N, float ndl) {
  if (uShadowOn < 0.5) return 1.0;
  float texel = max(uMapCm.x, uMapCm.y) / float(textureSize(uDepthMap, 0).x);
  float c = max(abs(ndl), 0.12);
  float tanT = sqrt(1.0 - c * c) / c;
  vec3 p = lightCoord(world + N * (texel + 0.3 * clamp(1.0 - ndl, 0.0, 1.0)));
  // Depth (cm, away from the light) of the tangent plane per cm along the light's x and y.
  vec2 slope = vec2(dot(N, uLightX), dot(N, uLightY)) / (sign(ndl + 1e-6) * c);
  float bias = 0.05 + 1.5 * texel * tanT;
  float sum = 0.0;
  for (int i = 0; i < DISC_TAPS; i++) {
    vec2 o = DISC[i] * uSoftCm;
    float z = p.z + clamp(dot(o, slope), -2.0, 2.0) / uDepthRange;
    sum += bilinearTrans(p.xy + o / uMapCm, z, bias);
  }
  return sum / float(DISC_TAPS);
}
`;

export const HAIR_VERT = /* glsl */ `
precision highp float;
precision highp int;
precision highp sampler2D;
uniform mat4 projectionMatrix;
uniform mat4 viewMatrix;
uniform vec3 cameraPosition;
uniform vec2 uViewport;   // drawing buffer (or shadow map) size in pixels
uniform float uWidth;     // strand width at the root, cm (already widened by the level of detail)
uniform float uMinPx;     // narrowest ribbon drawn, px
uniform float uPushCm;    // moves the ribbon away from the eye (the OIT depth prepass)
uniform float uAaPx;      // extra width for the analytic edge fall-off (OIT), px
uniform int uSub;         // ribbon pieces per control segment
uniform sampler2D uPoints; // texel (k, s): control point k of strand s (xyz)
uniform int uPointsPerStrand;
out vec3 vWorld;
out vec3 vTangent;
out float vCoverage;
out float vU;
out float vSide;
out float vHalfPx;
flat out float vStrand;

void main() {
  // One instance per strand; vertex 2e and 2e + 1 are the two sides of the ribbon at end e.
  int P = uPointsPerStrand;
  int s = gl_InstanceID;
  int e = gl_VertexID >> 1;
  float side = (gl_VertexID & 1) == 1 ? 1.0 : -1.0;
  int seg = min(e / uSub, P - 2);
  float t = float(e - seg * uSub) / float(uSub);
  vec3 p0 = texelFetch(uPoints, ivec2(seg, s), 0).xyz;
  vec3 p1 = texelFetch(uPoints, ivec2(seg + 1, s), 0).xyz;
  vec3 pm = seg > 0 ? texelFetch(uPoints, ivec2(seg - 1, s), 0).xyz : 2.0 * p0 - p1;
  vec3 pn = seg + 2 < P ? texelFetch(uPoints, ivec2(seg + 2, s), 0).xyz : 2.0 * p1 - p0;
  // Uniform Catmull-Rom: position and derivative from one set of coefficients.
  vec3 c1 = p1 - pm, c2 = 2.0 * pm - 5.0 * p0 + 4.0 * p1 - pn, c3 = -pm + 3.0 * p0 - 3.0 * p1 + pn;
  vec3 P3 = p0 + 0.5 * t * (c1 + t * (c2 + t * c3));
  vec3 T = 0.5 * (c1 + t * (2.0 * c2 + t * 3.0 * c3));
  T = dot(T, T) > 1e-12 ? normalize(T) : normalize(p1 - p0 + vec3(0.0, 1e-6, 0.0));
  float u = (float(seg) + t) / float(P - 1);

  vec4 c = projectionMatrix * (viewMatrix * vec4(P3 + uPushCm * normalize(P3 - cameraPosition), 1.0));
  // Screen direction of the tangent: derivative of c.xy / c.w along T.
  vec4 ct = projectionMatrix * (viewMatrix * vec4(T, 0.0));
  vec2 dir = (ct.xy * c.w - c.xy * ct.w) * uViewport;
  dir = dot(dir, dir) > 1e-12 ? normalize(dir) : vec2(1.0, 0.0);
  vec2 nrm = vec2(-dir.y, dir.x);
  // Pixels per cm at this depth; the same expression holds for the orthographic light camera.
  float pxPerCm = projectionMatrix[1][1] * 0.5 * uViewport.y / c.w;
  // Width tapers over the outer half of the strand to a fifth at the tip (the files' widths:
  // core/hair/strand-width.ts).
  float wPx = uWidth * (1.0 - ${glf(1 - W.tipShare)} * smoothstep(${glf(W.taperFrom)}, 1.0, u)) * pxPerCm;
  float drawPx = max(wPx, uMinPx) + uAaPx;
  c.xy += nrm * side * (0.5 * drawPx) * 2.0 / uViewport * c.w;
  gl_Position = c;
  vWorld = P3;
  vTangent = T;
  vCoverage = wPx / max(wPx, uMinPx);
  vHalfPx = uAaPx > 0.0 ? 0.5 * drawPx : 1e6;
  vU = u;
  vSide = side;
  vStrand = float(s);
}
`;

/** sRGB transfer: hair colours and the light rig are linear; the canvas shows sRGB. */
const SRGB_GLSL = /* glsl */ `
vec3 toSrgb(vec3 c) {
  c = clamp(c, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(0.0031308, c));
}`;

/**
 * The three lights every lit material shares, all turning with the camera: a key (casts the
 * deep opacity shadows), a fill from the other side and low, and a rim from behind that
 * outlines the silhouette. Their strengths sum to about 1 on a surface facing the viewer, so a
 * colour renders as itself there.
 */
const LIGHTS_GLSL = /* glsl */ `
uniform vec3 uEye;
uniform vec3 uLightDir;     // key, towards the light
uniform vec3 uLightColour;
uniform vec3 uFillDir;
uniform vec3 uFillColour;
uniform vec3 uRimDir;
uniform vec3 uRimColour;
uniform vec3 uAmbient;`;

/**
 * A hair fragment's alpha in the transparent pass: analytic anti-aliasing (a ribbon narrower
 * than its drawn pixel covers only part of it, its edges fall off smoothly), the tip fade and
 * the fibre's own translucency.
 */
const HAIR_ALPHA_GLSL = /* glsl */ `
float hairAlpha(float coverage, float u, float side, float halfPx) {
  // Tips fade over the last part of the strand, so ends look like hair, not a broom.
  float tip = 1.0 - ${glf(1 - W.fadeTo)} * smoothstep(${glf(W.fadeFrom)}, 1.0, u);
  // Share of the pixel on the ribbon's side of its edge (the ribbon is drawn a pixel wider).
  float edge = clamp((1.0 - abs(side)) * halfPx, 0.0, 1.0);
  return clamp(${glf(W.opacity)} * coverage * tip * edge, 0.0, 1.0);
}`;

/**
 * Depth prepass of the hair. For level 3's blended hair: every pixel keeps only the nearest
 * strand. For OIT: pushed uPushCm back and only where a strand is more than faint, so the
 * transparent pass blends the front layer of hair (and faint tips over what lies behind them)
 * while the hair deeper inside, hidden anyway, does not muddy the average. The bar is low: a
 * strand a few tenths of a pixel wide (alpha about 0.3) must write, or pixels between such
 * strands blend the dark inner hair while their neighbours do not, a salt-and-pepper of dark dots.
 */
export const HAIR_PREPASS_FRAG = /* glsl */ `
precision highp float;
${HAIR_ALPHA_GLSL}
in float vCoverage;
in float vU;
in float vSide;
in float vHalfPx;
out vec4 fragColor;
void main() {
#ifdef OIT
  if (hairAlpha(vCoverage, vU, vSide, vHalfPx) < 0.15) discard;
#endif
  fragColor = vec4(1.0);
}
`;

export const HAIR_FRAG = /* glsl */ `
precision highp float;
precision highp int;
${SHADOW_LOOKUP}
${LIGHTS_GLSL}
${SRGB_GLSL}
${HAIR_ALPHA_GLSL}
uniform vec3 uHeadCentre;
uniform vec3 uColour;       // linear RGB
uniform float uSeed;
uniform float uHighlight;   // 1: tinted green
uniform float uOpacity;     // overlay opacity (level 3 draws hair semi-transparent)
uniform vec3 uLobes;        // gains of the R, TT and TRT lobes
uniform float uAoKappa;     // inner-hair darkening per unit of deep opacity
uniform float uNearCm;      // distance from the eye to the nearest hair (OIT weights)
uniform float uHairGain;
in vec3 vWorld;
in vec3 vTangent;
in float vU;
in float vCoverage;
in float vSide;
in float vHalfPx;
flat in float vStrand;
#ifdef OIT
layout(location = 0) out vec4 accum;
layout(location = 1) out vec4 revealWeight;
#else
out vec4 fragColor;
#endif

float hash01(uint x) {
  x ^= x >> 16; x *= 0x7feb352du; x ^= x >> 15; x *= 0x846ca68bu; x ^= x >> 16;
  return float(x) / 4294967295.0;
}
// Longitudinal lobe (unnormalised Gaussian in the half angle).
float lobe(float x, float beta) { return exp(-0.5 * x * x / (beta * beta)); }

// Marschner-style scattering (Marschner et al. 2003, in the simplified form of Karis 2016):
// R reflects off the cuticle (white, shifted towards the root), TT passes through the fibre
// (tinted, strongest with the light behind), TRT reflects inside it (tinted, shifted to the tip).
vec3 marschner(vec3 T, vec3 V, vec3 L, vec3 base, float shift) {
  float sinI = clamp(dot(T, L), -1.0, 1.0), sinO = clamp(dot(T, V), -1.0, 1.0);
  float thI = asin(sinI), thO = asin(sinO);
  float thH = 0.5 * (thI + thO);
  float cosD = max(cos(0.5 * (thO - thI)), 0.2);
  vec3 Lp = L - sinI * T, Vp = V - sinO * T;
  // Rounding can take the cosine just past -1 (light and eye on opposite sides, as with the rim
  // light): the square root below would then be NaN, and one NaN fragment blackens its OIT pixel.
  float cosPhi = clamp(dot(Lp, Vp) * inversesqrt(max(dot(Lp, Lp) * dot(Vp, Vp), 1e-8)), -1.0, 1.0);
  float a = -0.07 + shift;
  float r = lobe(thH - a, 0.16) * 0.25 * sqrt(max(0.0, 0.5 + 0.5 * cosPhi));
  float tt = lobe(thH + 0.5 * a, 0.09) * exp(-3.65 * cosPhi - 3.98);
  float trt = lobe(thH + 1.5 * a, 0.3) * exp(17.0 * cosPhi - 16.78);
  vec3 tint = pow(base, vec3(0.5 / cosD));
  return uLobes.x * r * mix(vec3(1.0), base, 0.4) + uLobes.y * tt * tint + uLobes.z * trt * base;
}

void main() {
#ifdef REVEAL
  // The coverage pass of OIT: every strand in front of the head takes its share of the pixel
  // (revealage only), so hair seen through the gaps of the front layer covers what it covers.
  accum = vec4(0.0, 0.0, 0.0, hairAlpha(vCoverage, vU, vSide, vHalfPx) * uOpacity);
  revealWeight = vec4(0.0);
  return;
#endif
  uint id = uint(vStrand) * 2654435761u + uint(uSeed);
  float r1 = hash01(id), r2 = hash01(id ^ 0x9e3779b9u), r3 = hash01(id + 0x68bc21ebu);
  // Per strand: a little lighter or darker, warmer or cooler, averaging to the chosen colour.
  vec3 base = uColour * (0.8 + 0.4 * r1) * mix(vec3(0.97, 1.0, 1.04), vec3(1.03, 1.0, 0.96), r2);
  vec3 T = normalize(vTangent);
  vec3 V = normalize(uEye - vWorld);
  vec3 N = normalize(vWorld - uHeadCentre);
  float jitter = (r3 - 0.5) * 0.08;
  float sh = transmittance(vWorld);
  // The same deep opacity layers say how deep inside the hair a point lies: ambient occlusion.
  float ao = exp(-uAoKappa * hairDepthOpacity(vWorld)) * mix(0.55, 1.0, smoothstep(0.0, 0.3, vU));
  // Kajiya-Kay diffuse, each light weighted by which side of the hair volume it reaches.
  float tl = dot(T, uLightDir), tf = dot(T, uFillDir), tr = dot(T, uRimDir);
  float keyFacing = clamp((dot(N, uLightDir) + 0.6) / 1.6, 0.0, 1.0);
  float fillFacing = clamp((dot(N, uFillDir) + 0.5) / 1.5, 0.0, 1.0);
  vec3 diffuse = uLightColour * sh * keyFacing * sqrt(max(0.0, 1.0 - tl * tl));
  diffuse += uFillColour * ao * fillFacing * sqrt(max(0.0, 1.0 - tf * tf));
  diffuse += uRimColour * ao * 0.4 * sqrt(max(0.0, 1.0 - tr * tr));
  diffuse += uAmbient * ao;
  vec3 spec = uLightColour * sh * marschner(T, V, uLightDir, base, jitter);
  spec += uRimColour * ao * marschner(T, V, uRimDir, base, jitter);
  // Kajiya-Kay's diffuse (the sine to the tangent) averages well under a Lambert surface's
  // facing term: the gain brings lit hair back to its chosen colour.
  vec3 col = base * diffuse * uHairGain + spec;
  // A soft shoulder on the brightest channel, scaling all three alike: a highlight on blond
  // hair gets brighter without clipping one channel first and turning yellow-white.
  float peak = max(col.r, max(col.g, col.b));
  if (peak > 0.7) col *= (0.7 + 0.3 * (1.0 - exp((0.7 - peak) / 0.3))) / peak;
  col = mix(col, vec3(0.02, 0.6, 0.06), 0.6 * uHighlight);
#ifdef OIT
  // Weighted blended OIT (McGuire and Bavoil 2013); the weight falls off behind the nearest
  // hair and is scaled to keep faint layers out of half-float subnormals, dense ones below 65504.
  float a = hairAlpha(vCoverage, vU, vSide, vHalfPx) * uOpacity;
  float d = max(0.0, length(uEye - vWorld) - uNearCm);
  float w = 8.0 * a * max(exp(-2.0 * d), 1e-3);
  // the colour of the front layer; the coverage pass (REVEAL) has counted every strand's alpha
  accum = vec4(col * w, 0.0);
  revealWeight = vec4(w, 0.0, 0.0, 0.0);
#else
  // Opaque ribbons at their true width (never under uMinPx): MSAA samples give the coverage,
  // which adds up correctly where strands overlap. Level 3 blends the whole hair instead.
  fragColor = vec4(toSrgb(col), uOpacity);
#endif
}
`;

/** Resolves the weighted blended hair layer over the opaque frame (premultiplied over). */
export const OIT_VERT = /* glsl */ `
in vec3 position;
void main() { gl_Position = vec4(position.xy, 0.0, 1.0); }
`;
export const OIT_COMPOSITE_FRAG = /* glsl */ `
precision highp float;
${SRGB_GLSL}
uniform sampler2D uAccum;
uniform sampler2D uWeight;
out vec4 fragColor;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 acc = texelFetch(uAccum, p, 0);
  float w = texelFetch(uWeight, p, 0).r;
  float cover = 1.0 - acc.a;
  if (cover < 1e-4) discard;
  vec3 c = acc.rgb / max(w, 1e-6);
  fragColor = vec4(toSrgb(c) * cover, cover);
}
`;

/** Light depth pass: nearest occluder only, colour is unused. */
export const DEPTH_FRAG = /* glsl */ `
precision highp float;
in float vCoverage;
out vec4 fragColor;
void main() { fragColor = vec4(1.0); }
`;

/** Deep opacity pass: additive; each fragment adds its opacity to its own layer and all deeper ones. */
export const OPACITY_FRAG = /* glsl */ `
precision highp float;
uniform sampler2D uDepthMap;
uniform vec2 uMapSize;
uniform vec4 uLayers;
uniform float uDepthRange;
uniform float uAlpha;
uniform float uDepthOffset; // pushes the head's opacity a little deeper than its surface
in float vCoverage;
out vec4 fragColor;
void main() {
  float z0 = texture(uDepthMap, gl_FragCoord.xy / uMapSize).r;
  float dd = (gl_FragCoord.z - z0) * uDepthRange + uDepthOffset;
  float a = uAlpha * vCoverage;
  fragColor = a * vec4(step(dd, uLayers.x), step(dd, uLayers.y), step(dd, uLayers.z), 1.0);
}
`;

export const HEAD_VERT = /* glsl */ `
precision highp float;
uniform mat4 projectionMatrix;
uniform mat4 viewMatrix;
in vec3 position;
in vec3 normal;
in float scalp;
out vec3 vWorld;
out vec3 vNormal;
out float vScalp;
out float vCoverage;
void main() {
  vWorld = position;
  vNormal = normal;
  vScalp = scalp;
  vCoverage = 1.0;
  gl_Position = projectionMatrix * viewMatrix * vec4(position, 1.0);
}
`;

export const HEAD_FRAG = /* glsl */ `
precision highp float;
${SHADOW_LOOKUP}
${LIGHTS_GLSL}
${SRGB_GLSL}
uniform vec3 uSkin;
uniform float uShowScalp;
uniform vec3 uFootCentre;
uniform vec3 uFootNormal;
uniform float uFootRadius; // 0: no footprint
in vec3 vWorld;
in vec3 vNormal;
in float vScalp;
out vec4 fragColor;
void main() {
  vec3 N = normalize(vNormal);
  vec3 V = normalize(uEye - vWorld);
  if (dot(N, V) < 0.0) N = -N; // open meshes: inside faces shade like outside ones
  vec3 L = uLightDir;
  float ndl = dot(N, L);
  // Self-shadowing is meaningful only where the surface faces the light: fading the shadow in
  // with N.L keeps the terminator (already darkened by the wrapped diffuse) free of the map's
  // grazing-angle stripes, while cast shadows (nose, hair) stay wherever the surface is lit.
  float sh = mix(1.0, transmittanceSoft(vWorld, N, ndl), smoothstep(-0.25, 0.05, ndl));
  // Matte skin: wrapped diffuse, a warm band at the terminator (light scattered under the skin),
  // a faint broad sheen, and sky/ground ambient.
  float wrapD = max(0.0, (ndl + 0.25) / 1.25);
  vec3 scatter = vec3(0.35, 0.1, 0.05) * smoothstep(-0.25, 0.2, ndl) * (1.0 - smoothstep(0.2, 0.8, ndl));
  vec3 H = normalize(L + V);
  float spec = pow(max(0.0, dot(N, H)), 18.0) * 0.05 * step(0.0, ndl);
  float rim = pow(1.0 - max(0.0, dot(N, V)), 3.0) * 0.06;
  vec3 amb = uAmbient * mix(0.55, 1.0, N.y * 0.5 + 0.5);
  // The fill softens what the key's shadow leaves (the nose's shadow on the lip is no hard
  // wedge); the rim outlines the silhouette from behind.
  float fill = max(0.0, (dot(N, uFillDir) + 0.3) / 1.3);
  float rimL = max(0.0, dot(N, uRimDir)) * pow(1.0 - max(0.0, dot(N, V)), 2.0);
  vec3 col = uSkin * (amb + uLightColour * sh * (wrapD + scatter) + uFillColour * fill) + uLightColour * sh * spec
    + uRimColour * rimL * 0.6 + rim;
  if (uShowScalp > 0.5) {
    float w = max(fwidth(vScalp), 1e-4);
    float line = 1.0 - smoothstep(0.0, 1.5 * w, abs(vScalp - 0.5));
    col = mix(col, col * vec3(0.85, 0.95, 1.15), 0.35 * step(0.5, vScalp));
    col = mix(col, vec3(0.1, 0.45, 1.0), line);
  }
  if (uFootRadius > 0.0) {
    vec3 d = vWorld - uFootCentre;
    float h = dot(d, uFootNormal);
    float rr = length(d - h * uFootNormal);
    float w = max(fwidth(rr), 1e-4);
    float ring = (1.0 - smoothstep(0.0, 1.5 * w, abs(rr - uFootRadius))) * step(abs(h), uFootRadius);
    col = mix(col, vec3(1.0, 1.0, 1.0), ring);
  }
  fragColor = vec4(toSrgb(col), 1.0);
}
`;

/** Copies a finished frame onto the canvas, pixel for pixel. */
export const COPY_FRAG = /* glsl */ `
precision highp float;
uniform sampler2D uFrame;
out vec4 fragColour;
void main() { fragColour = texelFetch(uFrame, ivec2(gl_FragCoord.xy), 0); }
`;
