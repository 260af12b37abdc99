// The lit surface shader: diffuse, normal and specular maps under every scene light, plus
// the glow `map` (emissive, also what the glow post-process blooms) and the sound wavefront.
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
uniform vec2 uDiffuseScroll;
uniform vec3 uCameraPosition;
uniform vec4 uTint;
uniform float uSpecularPower;
uniform float uGlowStrength;
uniform float uTime;
uniform float uAlphaCutoff;

layout(location = 0) out vec4 fragColour;
layout(location = 1) out vec4 fragGlow; // what the glow post-process blooms (ignored when it is off)

void main() {
    vec2 uv = vUv + uDiffuseScroll * uTime;
    vec4 albedo = texture(uDiffuse, uv) * uTint * vColour;
#ifdef ALPHA_TEST
    if (albedo.a < uAlphaCutoff) discard;
#endif
    vec3 n = normalize(vNormal);
    vec3 t = normalize(vTangent.xyz - n * dot(n, vTangent.xyz));
    vec3 b = cross(n, t) * vTangent.w;
    vec3 mapped = texture(uNormal, vUv).xyz * 2.0 - 1.0;
    n = normalize(mat3(t, b, n) * mapped);
    vec3 v = normalize(uCameraPosition - vWorld);
    vec3 colour = shadeLights(vWorld, n, v, albedo.rgb, texture(uSpecular, vUv).rgb, uSpecularPower);
    colour += soundLight(vWorld, albedo.rgb);
    vec3 glow = texture(uMap, vUv).rgb * uGlowStrength;
    colour += glow;
    fragColour = vec4(colour, albedo.a);
    fragGlow = vec4(glow, 1.0);
}
