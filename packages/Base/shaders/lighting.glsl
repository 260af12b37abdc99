// Scene lights for lit passes: point (fades to zero at its range), box (an axis-aligned
// volume lit through an attenuation texture in the horizontal plane and a falloff texture
// vertically, the thesis's box light; the sound halo uses the halo texture) and directional
// (moonlight).
//
// The renderer compiles one variant per light budget: KAGE_POINT_LIGHTS, KAGE_BOX_LIGHTS and
// KAGE_DIRECTIONAL_LIGHTS are compile-time counts (rounded up to a few sizes; the extra slots
// hold black lights), and the arrays hold the points first, then the boxes, then the
// directionals. Constant trip counts let the compiler unroll every loop and index the
// uniform arrays with constants: llvmpipe runs a loop with a uniform-but-unknown count as a
// masked loop whose array reads are per-lane gathers, which cost more than the lighting maths
// (doc/render.md, "Lit pass cost").
#ifndef KAGE_POINT_LIGHTS
#define KAGE_POINT_LIGHTS 0
#endif
#ifndef KAGE_BOX_LIGHTS
#define KAGE_BOX_LIGHTS 0
#endif
#ifndef KAGE_DIRECTIONAL_LIGHTS
#define KAGE_DIRECTIONAL_LIGHTS 0
#endif
const int kPointLights = KAGE_POINT_LIGHTS;
const int kBoxLights = KAGE_BOX_LIGHTS;
const int kDirectionalLights = KAGE_DIRECTIONAL_LIGHTS;
const int kLightSlots = kPointLights + kBoxLights + kDirectionalLights + 1; // + 1: GLSL has no empty arrays
uniform vec4 uLightPosition[kLightSlots]; // xyz position
uniform vec4 uLightColour[kLightSlots];   // rgb colour times intensity, a: point 1 / range
uniform vec4 uLightShape[kLightSlots];    // box: half extents and w = 1 for the halo texture; directional: -direction, normalised
uniform sampler2D uBoxAttenuation;
uniform sampler2D uHaloAttenuation;
uniform sampler2D uBoxFalloff;
uniform vec3 uAmbient;

// Blinn-Phong specular term for a unit light direction l; zero when the light is behind the surface.
float blinnPhong(vec3 n, vec3 l, vec3 v, float ndl, float power) {
    vec3 h = l + v;
    float ndh = max(dot(n, h), 1e-6) * inversesqrt(max(dot(h, h), 1e-12));
    return ndl > 0.0 ? exp2(power * log2(ndh)) : 0.0;
}

vec3 shadeLights(vec3 p, vec3 n, vec3 v, vec3 albedo, vec3 specular, float power) {
    vec3 sum = uAmbient * albedo;
    for (int i = 0; i < kPointLights; ++i) {
        vec3 toLight = uLightPosition[i].xyz - p;
        float d2 = dot(toLight, toLight);
        float inverse = inversesqrt(max(d2, 1e-8));
        vec3 l = toLight * inverse;
        float x = clamp(1.0 - d2 * inverse * uLightColour[i].a, 0.0, 1.0);
        float ndl = dot(n, l);
        sum += uLightColour[i].rgb * (x * x) * (albedo * max(ndl, 0.0) + specular * blinnPhong(n, l, v, ndl, power));
    }
    for (int i = kPointLights; i < kPointLights + kBoxLights; ++i) {
        // Box light: intensity = attenuation(x, z) * falloff(y) inside the box, nothing outside.
        vec4 ls = uLightShape[i];
        vec3 q = (p - uLightPosition[i].xyz) / max(ls.xyz, vec3(1e-4));
        float inside = step(abs(q.x), 1.0) * step(abs(q.y), 1.0) * step(abs(q.z), 1.0);
        vec2 uv = clamp(q.xz * 0.5 + 0.5, 0.0, 1.0);
        float attenuation = mix(textureLod(uBoxAttenuation, uv, 0.0).r, textureLod(uHaloAttenuation, uv, 0.0).r, ls.w);
        float falloff = textureLod(uBoxFalloff, vec2(clamp(abs(q.y), 0.0, 1.0), 0.5), 0.0).r;
        sum += uLightColour[i].rgb * albedo * (inside * attenuation * falloff);
    }
    for (int i = kPointLights + kBoxLights; i < kPointLights + kBoxLights + kDirectionalLights; ++i) {
        vec3 l = uLightShape[i].xyz;
        float ndl = dot(n, l);
        sum += uLightColour[i].rgb * (albedo * max(ndl, 0.0) + specular * blinnPhong(n, l, v, ndl, power));
    }
    return sum;
}
