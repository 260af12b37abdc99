// The lit surface shader: diffuse, normal and specular maps under every scene light, plus
// the glow `map` (emissive, also what the glow post-process blooms) and the sound wavefront.
//
// Texture fetches are the other big cost on llvmpipe (about as much as two point lights
// each), so the renderer removes the ones that cannot change the picture: an alias bound to
// a single-colour texture (white, black, flat normal) becomes a uniform
// (KAGE_CONSTANT_<ALIAS>), and a specular map that is the diffuse file itself reuses the
// diffuse fetch (KAGE_SPECULAR_FROM_DIFFUSE).
#include "Base/shaders/lighting.glsl"
#include "Base/shaders/soundwaves.glsl"

in vec3 vWorld;
in vec3 vNormal;
in vec4 vTangent;
in vec2 vUv;
in vec4 vColour;

uniform sampler2D uDiffuse;
uniform sampler2D uNormal;
uniform sampler2D uSpecular;
uniform sampler2D uMap;
uniform vec4 uDiffuseConstant;
uniform vec4 uNormalConstant;
uniform vec4 uSpecularConstant;
uniform vec4 uMapConstant;
uniform vec2 uDiffuseScroll;
uniform vec3 uCameraPosition;
uniform vec4 uTint;
uniform float uSpecularPower;
uniform float uGlowStrength;
uniform float uTime;
uniform float uAlphaCutoff;

#ifdef KAGE_CONSTANT_DIFFUSE
#define DIFFUSE(uv) uDiffuseConstant
#else
#define DIFFUSE(uv) texture(uDiffuse, uv)
#endif
#ifdef KAGE_CONSTANT_NORMAL
#define NORMAL(uv) uNormalConstant
#else
#define NORMAL(uv) texture(uNormal, uv)
#endif
#ifdef KAGE_CONSTANT_SPECULAR
#define SPECULAR(uv) uSpecularConstant
#else
#define SPECULAR(uv) texture(uSpecular, uv)
#endif
#ifdef KAGE_CONSTANT_MAP
#define MAP(uv) uMapConstant
#else
#define MAP(uv) texture(uMap, uv)
#endif

// Flip-books (animated textures, frames stacked vertically): x = frame count, y = the
// frame's row counted from the bottom. Only compiled in for materials that have them.
uniform vec2 uDiffuseFlipbook;
uniform vec2 uMapFlipbook;
vec2 flipbook(vec2 uv, vec2 book) { return vec2(uv.x, (fract(uv.y) + book.y) / book.x); }

layout(location = 0) out vec4 fragColour;
layout(location = 1) out vec4 fragGlow; // what the glow post-process blooms (ignored when it is off)

void main() {
    vec2 uv = vUv + uDiffuseScroll * uTime;
#ifdef KAGE_FLIPBOOK_DIFFUSE
    uv = flipbook(uv, uDiffuseFlipbook);
#endif
    vec4 diffuseTexel = DIFFUSE(uv);
    vec4 albedo = diffuseTexel * uTint * vColour;
#ifdef ALPHA_TEST
    if (albedo.a < uAlphaCutoff) discard;
#endif
    vec3 n = normalize(vNormal);
    vec3 t = normalize(vTangent.xyz - n * dot(n, vTangent.xyz));
    vec3 b = cross(n, t) * vTangent.w;
    vec3 mapped = NORMAL(vUv).xyz * 2.0 - 1.0;
    n = normalize(mat3(t, b, n) * mapped);
    vec3 v = normalize(uCameraPosition - vWorld);
#ifdef KAGE_SPECULAR_FROM_DIFFUSE
    vec3 specular = diffuseTexel.rgb;
#else
    vec3 specular = SPECULAR(vUv).rgb;
#endif
    vec3 colour = shadeLights(vWorld, n, v, albedo.rgb, specular, uSpecularPower);
    colour += soundLight(vWorld, albedo.rgb);
#ifdef KAGE_FLIPBOOK_MAP
    vec3 glow = MAP(flipbook(vUv, uMapFlipbook)).rgb * uGlowStrength;
#else
    vec3 glow = MAP(vUv).rgb * uGlowStrength;
#endif
    colour += glow;
    fragColour = vec4(colour, albedo.a);
    fragGlow = vec4(glow, 1.0);
}
