// Scene lights for lit passes: point (fades to zero at its range), box (an axis-aligned
// volume lit through an attenuation texture in the horizontal plane and a falloff texture
// vertically, the thesis's box light; the sound halo uses the halo texture) and directional
// (moonlight). Up to kMaxLights at once. The renderer orders lights by type (points, then
// boxes, then directionals) so each loop below runs only the code of its own type: llvmpipe
// executes both sides of a branch, so a per-light type switch would make every light pay
// for the box light's texture fetches.
const int kMaxLights = 16;
uniform ivec3 uLightCounts;              // points, boxes, directionals (in that order in the arrays)
uniform vec4 uLightPosition[kMaxLights]; // xyz position
uniform vec4 uLightColour[kMaxLights];   // rgb colour times intensity, a: point range
uniform vec4 uLightShape[kMaxLights];    // box: half extents and w = 1 for the halo texture; directional: direction
uniform sampler2D uBoxAttenuation;
uniform sampler2D uHaloAttenuation;
uniform sampler2D uBoxFalloff;
uniform vec3 uAmbient;

vec3 shadeLights(vec3 p, vec3 n, vec3 v, vec3 albedo, vec3 specular, float power) {
    vec3 sum = uAmbient * albedo;
    int points = uLightCounts.x;
    int boxes = points + uLightCounts.y;
    int all = boxes + uLightCounts.z;
    for (int i = 0; i < points; ++i) {
        vec3 toLight = uLightPosition[i].xyz - p;
        float d = length(toLight);
        vec3 l = toLight / max(d, 1e-4);
        float x = clamp(1.0 - d / max(uLightColour[i].a, 1e-4), 0.0, 1.0);
        float ndl = max(dot(n, l), 0.0);
        float spec = pow(max(dot(n, normalize(l + v)), 0.0), power) * step(0.0, dot(n, l));
        sum += uLightColour[i].rgb * (x * x) * (albedo * ndl + specular * spec);
    }
    for (int i = points; i < boxes; ++i) {
        // Box light: intensity = attenuation(x, z) * falloff(y) inside the box, nothing outside.
        vec4 ls = uLightShape[i];
        vec3 q = (p - uLightPosition[i].xyz) / max(ls.xyz, vec3(1e-4));
        float inside = step(abs(q.x), 1.0) * step(abs(q.y), 1.0) * step(abs(q.z), 1.0);
        vec2 uv = clamp(q.xz * 0.5 + 0.5, 0.0, 1.0);
        float attenuation = mix(textureLod(uBoxAttenuation, uv, 0.0).r, textureLod(uHaloAttenuation, uv, 0.0).r, ls.w);
        float falloff = textureLod(uBoxFalloff, vec2(clamp(abs(q.y), 0.0, 1.0), 0.5), 0.0).r;
        sum += uLightColour[i].rgb * albedo * (inside * attenuation * falloff);
    }
    for (int i = boxes; i < all; ++i) {
        vec3 l = -normalize(uLightShape[i].xyz);
        float ndl = max(dot(n, l), 0.0);
        float spec = pow(max(dot(n, normalize(l + v)), 0.0), power) * step(0.0, dot(n, l));
        sum += uLightColour[i].rgb * (albedo * ndl + specular * spec);
    }
    return sum;
}
